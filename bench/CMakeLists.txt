find_package(benchmark REQUIRED)

# sappo_add_benchmark(<name> <source> <libs...>)
function(sappo_add_benchmark name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SAPPO_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
  sappo_target_defaults(${name})
endfunction()

sappo_add_benchmark(bench_coverage bench_coverage.cpp sappo::coverage)
# Generated buildings (tests/buildings) for the scaling benchmarks.
target_include_directories(bench_coverage PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_coverage PRIVATE nlohmann_json::nlohmann_json)

# The other libraries' benchmarks, each in bench/<area>.cmake.
foreach(area planner render firmware_config verify)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
endforeach()
