# The localization core's fixes per second (included by bench/CMakeLists.txt).
sappo_add_benchmark(bench_firmware_config ${CMAKE_CURRENT_SOURCE_DIR}/bench_firmware_config.cpp
                    sappo::core)
