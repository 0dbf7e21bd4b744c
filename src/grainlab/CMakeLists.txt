# The base layer beside math, for every other: errors, checkpoint binary I/O, atomic files.
file(GLOB GRAINLAB_BASE_SOURCES CONFIGURE_DEPENDS base/*.cpp)
add_library(grainlab_base STATIC ${GRAINLAB_BASE_SOURCES})
target_include_directories(grainlab_base PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grainlab_base PUBLIC fmt::fmt PRIVATE grainlab_warnings)

file(GLOB_RECURSE GRAINLAB_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
add_library(grainlab_engine STATIC ${GRAINLAB_ENGINE_SOURCES})
target_include_directories(grainlab_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grainlab_engine PUBLIC grainlab_base OpenMP::OpenMP_CXX fmt::fmt PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_IO_SOURCES CONFIGURE_DEPENDS io/*.cpp)
add_library(grainlab_io STATIC ${GRAINLAB_IO_SOURCES})
target_link_libraries(grainlab_io PUBLIC grainlab_engine grainlab_prep tomlplusplus::tomlplusplus PRIVATE ZLIB::ZLIB grainlab_warnings)

file(GLOB GRAINLAB_MEASURE_SOURCES CONFIGURE_DEPENDS measure/*.cpp)
add_library(grainlab_measure STATIC ${GRAINLAB_MEASURE_SOURCES})
target_link_libraries(grainlab_measure PUBLIC grainlab_engine PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_PREP_SOURCES CONFIGURE_DEPENDS prep/*.cpp)
add_library(grainlab_prep STATIC ${GRAINLAB_PREP_SOURCES})
target_link_libraries(grainlab_prep PUBLIC grainlab_engine grainlab_shapes grainlab_measure PRIVATE grainlab_warnings)

file(GLOB_RECURSE GRAINLAB_LAB_SOURCES CONFIGURE_DEPENDS lab/*.cpp)
add_library(grainlab_lab STATIC ${GRAINLAB_LAB_SOURCES})
target_link_libraries(grainlab_lab PUBLIC grainlab_prep grainlab_measure grainlab_io PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_OUTPUT_SOURCES CONFIGURE_DEPENDS output/*.cpp)
add_library(grainlab_output STATIC ${GRAINLAB_OUTPUT_SOURCES})
target_link_libraries(grainlab_output PUBLIC grainlab_engine PRIVATE ZLIB::ZLIB grainlab_warnings)

# The report pages' scripts: web/report bundled by esbuild (from web/node_modules, which the
# set-up installs with npm ci), then compiled in as text, one function each: the run report's
# (main.js, page_script()) and the calibration report's (calibration.js,
# calibration_page_script()).
set(GRAINLAB_ESBUILD ${PROJECT_SOURCE_DIR}/web/node_modules/.bin/esbuild)
if(NOT EXISTS ${GRAINLAB_ESBUILD})
  message(FATAL_ERROR "web/node_modules is missing: run `make setup` (it runs npm ci in web/)")
endif()
file(GLOB GRAINLAB_PAGE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/report/*.js)
set(GRAINLAB_PAGE_CPP "")
foreach(page main:page_script calibration:calibration_page_script)
  string(REPLACE ":" ";" parts ${page})
  list(GET parts 0 entry)
  list(GET parts 1 function)
  set(bundle ${CMAKE_BINARY_DIR}/report/${entry}.bundle.js)
  set(source ${CMAKE_BINARY_DIR}/report/${function}.cpp)
  add_custom_command(
    OUTPUT ${bundle}
    COMMAND ${GRAINLAB_ESBUILD} ${PROJECT_SOURCE_DIR}/web/report/${entry}.js --bundle --minify
            --format=iife --target=es2020 --charset=ascii --log-level=warning
            --outfile=${bundle}
    DEPENDS ${GRAINLAB_PAGE_SOURCES} ${PROJECT_SOURCE_DIR}/web/package-lock.json
    COMMENT "Bundling web/report/${entry}.js with esbuild")
  add_custom_command(
    OUTPUT ${source}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${bundle} -DOUTPUT=${source} -DFUNCTION=${function}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${bundle} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Compiling ${entry}.js into grainlab as ${function}()")
  list(APPEND GRAINLAB_PAGE_CPP ${source})
endforeach()

file(GLOB GRAINLAB_REPORT_SOURCES CONFIGURE_DEPENDS report/*.cpp)
add_library(grainlab_report STATIC ${GRAINLAB_REPORT_SOURCES} ${GRAINLAB_PAGE_CPP})
target_link_libraries(grainlab_report PUBLIC grainlab_output PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_SHAPES_SOURCES CONFIGURE_DEPENDS shapes/*.cpp)
add_library(grainlab_shapes STATIC ${GRAINLAB_SHAPES_SOURCES})
target_link_libraries(grainlab_shapes PUBLIC grainlab_base PRIVATE Eigen3::Eigen grainlab_warnings)

# Calibration: designs, targets and misfits, the journal, the optimiser (NLopt) and Morris's
# sensitivity; the command line runs the candidates (apps/grainlab/calibrate.cpp).
file(GLOB GRAINLAB_CALIBRATE_SOURCES CONFIGURE_DEPENDS calibrate/*.cpp)
add_library(grainlab_calibrate STATIC ${GRAINLAB_CALIBRATE_SOURCES})
target_link_libraries(grainlab_calibrate PUBLIC grainlab_lab grainlab_io PRIVATE ${GRAINLAB_NLOPT} nlohmann_json::nlohmann_json grainlab_warnings)
