# A program of your own that uses the SAPPO libraries, built against the installed package:
#   cmake --install build --prefix /opt/sappo
#   cmake -S examples/library -B build-example -DCMAKE_PREFIX_PATH=/opt/sappo
#   cmake --build build-example && ./build-example/coverage_example
cmake_minimum_required(VERSION 3.22)
project(sappo_library_example LANGUAGES CXX)
find_package(sappo REQUIRED)
add_executable(coverage_example main.cpp)
target_link_libraries(coverage_example PRIVATE sappo::coverage)
