file(GLOB GRAINLAB_ENGINE_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
add_library(grainlab_engine STATIC ${GRAINLAB_ENGINE_SOURCES})
target_include_directories(grainlab_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grainlab_engine PUBLIC OpenMP::OpenMP_CXX fmt::fmt PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_IO_SOURCES CONFIGURE_DEPENDS io/*.cpp)
add_library(grainlab_io STATIC ${GRAINLAB_IO_SOURCES})
target_link_libraries(grainlab_io PUBLIC grainlab_engine grainlab_prep grainlab_lab tomlplusplus::tomlplusplus PRIVATE ZLIB::ZLIB grainlab_warnings)

file(GLOB GRAINLAB_MEASURE_SOURCES CONFIGURE_DEPENDS measure/*.cpp)
add_library(grainlab_measure STATIC ${GRAINLAB_MEASURE_SOURCES})
target_link_libraries(grainlab_measure PUBLIC grainlab_engine PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_PREP_SOURCES CONFIGURE_DEPENDS prep/*.cpp)
add_library(grainlab_prep STATIC ${GRAINLAB_PREP_SOURCES})
target_link_libraries(grainlab_prep PUBLIC grainlab_engine grainlab_measure PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_LAB_SOURCES CONFIGURE_DEPENDS lab/*.cpp)
add_library(grainlab_lab STATIC ${GRAINLAB_LAB_SOURCES})
target_link_libraries(grainlab_lab PUBLIC grainlab_prep grainlab_measure PRIVATE grainlab_warnings)

file(GLOB GRAINLAB_OUTPUT_SOURCES CONFIGURE_DEPENDS output/*.cpp)
add_library(grainlab_output STATIC ${GRAINLAB_OUTPUT_SOURCES})
target_link_libraries(grainlab_output PUBLIC grainlab_engine grainlab_io PRIVATE ZLIB::ZLIB grainlab_warnings)
