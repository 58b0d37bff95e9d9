# Maps read back through their sidecar, byte-for-byte determinism, the CLI's refusals.
find_package(PNG REQUIRED)
sappo_add_test(test_render SOURCES test_render.cpp LIBS sappo_test_support sappo::render PNG::PNG)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support.hpp
