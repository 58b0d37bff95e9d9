sappo_add_benchmark(bench_planner ${CMAKE_CURRENT_SOURCE_DIR}/bench_planner.cpp sappo::planner)
