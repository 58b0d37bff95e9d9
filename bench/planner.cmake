sappo_add_benchmark(bench_planner ${CMAKE_CURRENT_SOURCE_DIR}/bench_planner.cpp sappo::planner)
target_include_directories(bench_planner PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_planner PRIVATE nlohmann_json::nlohmann_json)

# Generated floor plans for measuring the CLI on large buildings (tests/buildings).
add_executable(make_building ${PROJECT_SOURCE_DIR}/tests/buildings/make_building.cpp)
target_link_libraries(make_building PRIVATE nlohmann_json::nlohmann_json)
sappo_target_defaults(make_building)
