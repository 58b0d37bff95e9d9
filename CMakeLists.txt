cmake_minimum_required(VERSION 3.22)
project(sappo VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Planner for SAPPO ultrasonic indoor positioning deployments")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(SAPPO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAPPO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The libFuzzer programs (fuzz/): clang only, every target of ours under AddressSanitizer and
# UndefinedBehaviorSanitizer. A separate build tree: `sh setup.sh test` makes one in build-fuzz.
option(SAPPO_BUILD_FUZZERS "Build the libFuzzer harnesses with the sanitizers (clang)" OFF)
# On in CI (sh setup.sh test) so that a warning fails the build; off for users, whose compiler
# may be newer and warn about more.
option(SAPPO_WERROR "Treat compiler warnings as errors" OFF)

if(SAPPO_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SAPPO_BUILD_FUZZERS needs clang (Debian: clang-14 libclang-rt-14-dev; -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  # Every undefined behaviour stops the run, as a crash does, so that libFuzzer keeps the input.
  # -O1, as libFuzzer's documentation advises with the sanitizers (and quicker to build in CI).
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(SappoHelpers)

# Every dependency comes from a Debian 12 package; nothing is downloaded at build time.
find_package(Boost 1.74 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED)
# Debian ships two NLopt configs (C and C++ builds of the same API); either serves nlopt.hpp.
if(TARGET NLopt::nlopt)
  set(SAPPO_NLOPT NLopt::nlopt)
else()
  set(SAPPO_NLOPT NLopt::nlopt_cxx)
endif()
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Polyclipping REQUIRED)
# Sweet Home 3D homes (sweethome/): Debian's libzip-dev and libpugixml-dev.
find_package(Libzip MODULE REQUIRED)
find_package(pugixml REQUIRED)

# Dependencies point one way: core alone; geometry ← coverage ← planner; render, firmware_config
# and verification beside the planner; sweethome on geometry alone; the command-line tool (cli/) on top of them all.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(sweethome)
add_subdirectory(coverage)
add_subdirectory(planner)
add_subdirectory(render)
add_subdirectory(firmware_config)
add_subdirectory(verification)
add_subdirectory(cli)

if(SAPPO_BUILD_TESTS OR SAPPO_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()
if(SAPPO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SAPPO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

sappo_install_package()
