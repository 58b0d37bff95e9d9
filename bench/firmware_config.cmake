# The localization core's fixes per second (included by bench/CMakeLists.txt).
sappo_add_benchmark(bench_firmware_config ${CMAKE_CURRENT_SOURCE_DIR}/bench_firmware_config.cpp
                    sappo::core)
# Splitting a large house into radio zones (docs/firmware.md §4.1).
sappo_add_benchmark(bench_firmware_zones ${CMAKE_CURRENT_SOURCE_DIR}/bench_firmware_zones.cpp
                    sappo::firmware_config)
