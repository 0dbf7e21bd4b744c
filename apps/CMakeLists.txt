add_executable(grainlab grainlab/main.cpp grainlab/demo.cpp grainlab/prepare.cpp grainlab/run.cpp grainlab/run_folder.cpp grainlab/interrupt.cpp grainlab/calibrate.cpp grainlab/candidates.cpp grainlab/calibration_report.cpp grainlab/terminal.cpp)
target_link_libraries(grainlab PRIVATE grainlab_calibrate nlohmann_json::nlohmann_json grainlab_engine grainlab_prep grainlab_lab grainlab_io grainlab_output grainlab_report grainlab_warnings CLI11::CLI11 fmt::fmt)
target_compile_definitions(grainlab PRIVATE GRAINLAB_VERSION="${PROJECT_VERSION}")

add_executable(grainlab-bench grainlab-bench/main.cpp grainlab-bench/packings.cpp)
target_link_libraries(grainlab-bench PRIVATE grainlab_engine grainlab_shapes grainlab_io grainlab_warnings CLI11::CLI11 fmt::fmt)
