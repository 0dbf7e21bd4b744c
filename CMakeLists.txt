cmake_minimum_required(VERSION 3.25)
project(grainlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(GRAINLAB_WERROR "Treat compiler warnings as errors" OFF)
option(GRAINLAB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(GRAINLAB_FUZZ "Build the readers' fuzz harnesses (fuzz/; needs clang's libFuzzer)" OFF)
option(GRAINLAB_NATIVE "Optimise for this machine's processor (-march=native)" ON)

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
# Debian ships NLopt's C library and its C++ build under one package name: either will do
# (nlopt.hpp wraps the C interface).
find_package(NLopt REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(GRAINLAB_NLOPT NLopt::nlopt_cxx)
else()
  set(GRAINLAB_NLOPT NLopt::nlopt)
endif()

add_library(grainlab_warnings INTERFACE)
target_compile_options(grainlab_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${GRAINLAB_WERROR}>:-Werror>)
# Undefined behaviour stops the program (no recovery), so that a test meeting it fails.
if(GRAINLAB_SANITIZE)
  target_compile_options(grainlab_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(grainlab_warnings INTERFACE -fsanitize=address,undefined)
endif()
# Coverage feedback for libFuzzer in every object, the harnesses linked with its driver.
if(GRAINLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRAINLAB_FUZZ needs clang (libFuzzer): use `cmake --preset sanitize`")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# -O3 without -ffast-math, and no fused multiply-add contraction: the results must not depend on
# reassociation or on the instruction set, so a -march=native build gives the same bits as a
# generic one (checked with grainlab-bench's state_hash).
string(APPEND CMAKE_CXX_FLAGS_RELEASE " -O3")
# -fno-math-errno: sqrt need not set errno; -fno-trapping-math: no floating-point trap is ever
# enabled, so a division or square root may be made where its result is then not chosen. Both let
# the loops over contact batches, whose laws choose by selects, vectorise; neither changes a
# result (the state hashes of tests/golden_outputs.sh are the same bits).
add_compile_options(-ffp-contract=off -fno-math-errno -fno-trapping-math)
if(GRAINLAB_NATIVE)
  add_compile_options(-march=native)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_subdirectory(src/grainlab)
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)
if(GRAINLAB_FUZZ)
  add_subdirectory(fuzz)
endif()
