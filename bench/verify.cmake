# `sappo verify` on a million readings (included by bench/CMakeLists.txt).
sappo_add_benchmark(bench_verify ${CMAKE_CURRENT_SOURCE_DIR}/bench_verify.cpp sappo::verification)
