# Time limits, five times longer under the sanitizers (which run the code 3–5 times slower).
if(GRAINLAB_SANITIZE)
  set(GRAINLAB_TIMEOUT_SCALE 5)
else()
  set(GRAINLAB_TIMEOUT_SCALE 1)
endif()
math(EXPR GRAINLAB_UNIT_TIMEOUT "300 * ${GRAINLAB_TIMEOUT_SCALE}")

# Every tests/*_test.cpp becomes one ctest (no CMake edit needed), with a time limit.
include(GoogleTest)
file(GLOB GRAINLAB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The tests `make test` also runs under the sanitizers (label sanitize-quick, target of the same
# name, with the fuzz harnesses' short runs): the readers and the engine's state, a few
# minutes; `make test-sanitize` runs the whole suite so.
set(GRAINLAB_SANITIZE_QUICK checkpoint_test scenario_test errors_test mesh_wall_test
    membrane_test particle_membrane_test clump_test bond_test shapes_test)
add_custom_target(sanitize-quick)
foreach(test_source ${GRAINLAB_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  set(test_labels "")
  if(test_name IN_LIST GRAINLAB_SANITIZE_QUICK)
    set(test_labels sanitize-quick)
    add_dependencies(sanitize-quick ${test_name})
  endif()
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE grainlab_calibrate grainlab_engine grainlab_shapes grainlab_measure grainlab_prep grainlab_lab grainlab_io grainlab_output grainlab_report grainlab_warnings GTest::gtest_main)
  # One OpenMP thread per test (ctest runs tests side by side); tests that compare thread counts
  # set them explicitly.
  target_compile_definitions(${test_name} PRIVATE GRAINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${test_name} PROPERTIES TIMEOUT ${GRAINLAB_UNIT_TIMEOUT}
                       ENVIRONMENT OMP_NUM_THREADS=1
                       LABELS "${test_labels}")
endforeach()

# A test run by a script of tests/: `bash SCRIPT ARGS… WORK_DIR`, WORK_DIR a folder of the build
# named after the test, within `seconds` (scaled), on `threads` OpenMP threads; the script's own
# waits for a run scale with GRAINLAB_TIMEOUT_SCALE too.
function(grainlab_script_test name script seconds threads)
  math(EXPR limit "${seconds} * ${GRAINLAB_TIMEOUT_SCALE}")
  string(REPLACE "_" "-" work ${name})
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           ${CMAKE_BINARY_DIR}/${work})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${limit} ENVIRONMENT
                       "OMP_NUM_THREADS=${threads};GRAINLAB_TIMEOUT_SCALE=${GRAINLAB_TIMEOUT_SCALE}")
endfunction()

# The report page in headless Chromium (needs the grainlab program, node and chromium).
grainlab_script_test(report_page report_page.sh 450 1 $<TARGET_FILE:grainlab>)
# Ctrl-C while shearing, then resume: history, summary and every snapshot byte for byte.
grainlab_script_test(resume_snapshots resume_snapshots.sh 300 1 $<TARGET_FILE:grainlab>)
# The direct shear test end to end, with its report page in headless Chromium.
grainlab_script_test(report_shear_page report_shear_page.sh 300 1 $<TARGET_FILE:grainlab>)
# The command line's refusals (threads, run folder, a dry run's grain shapes).
grainlab_script_test(cli_errors cli_errors.sh 300 1 $<TARGET_FILE:grainlab>)
# --overwrite, folder locks and stale temporaries.
grainlab_script_test(run_folder_safety run_folder_safety.sh 300 1 $<TARGET_FILE:grainlab>)
# Golden outputs: short example runs and the benchmark reproduce their recorded bytes (about
# four minutes alone on 2 cores; the limit leaves room for a loaded machine).
grainlab_script_test(golden_outputs golden_outputs.sh 1500 2 $<TARGET_FILE:grainlab>
                     $<TARGET_FILE:grainlab-bench>)
# Several threads spin briefly at their barriers, then sleep, unless the user chose otherwise.
grainlab_script_test(barrier_waits barrier_waits.sh 120 1 $<TARGET_FILE:grainlab-bench>)
# The force pass's batch loops compile to SIMD arithmetic (an optimised GCC or clang build; the
# sanitizers' -O1 does not vectorise).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT GRAINLAB_SANITIZE)
  grainlab_script_test(vectorised_kernels vectorised_kernels.sh 60 1 $<TARGET_FILE:grainlab-bench>)
endif()
# kill -9 at every kind of atomic rename and write into a temporary of a run, and at its
# checkpoint: no finished file is ever partial, a resume or rerun gives the same bytes, nothing
# stale stays. The shim is loaded into grainlab (hence no sanitizer or fuzzer runtime of its own).
add_library(fault_shim MODULE fault_shim.cpp)
target_compile_options(fault_shim PRIVATE $<$<BOOL:${GRAINLAB_FUZZ}>:-fno-sanitize=fuzzer-no-link>)
grainlab_script_test(fault_injection fault_injection.sh 600 1 $<TARGET_FILE:grainlab>
                     $<TARGET_FILE:fault_shim>)
# grainlab calibrate: a twin experiment recovers known parameters, an interrupted calibration
# continues to the same answer, Morris's screening ranks what matters (about 5 minutes of two
# cores).
grainlab_script_test(calibration calibration.sh 1200 1 $<TARGET_FILE:grainlab>)
# The two longest start first, so that the others fill the cores beside them.
set_tests_properties(calibration golden_outputs PROPERTIES COST 100000)
