# Map rendering on the example house (included by bench/CMakeLists.txt).
sappo_add_benchmark(bench_render ${CMAKE_CURRENT_SOURCE_DIR}/bench_render.cpp sappo::render)
