# Maps read back through their sidecar, byte-for-byte determinism, the CLI's refusals.
find_package(PNG REQUIRED)
sappo_add_test(test_render SOURCES test_render.cpp LIBS sappo_test_support sappo::render PNG::PNG)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The verification pictures, and `sappo verify` writing them (docs/render.md).
sappo_add_test(test_verify_maps SOURCES test_verify_maps.cpp LIBS sappo_test_support sappo::render PNG::PNG)
# Labels on crowded maps: none covers another or a beacon, moved ids carry leaders.
sappo_add_test(test_labels SOURCES test_labels.cpp LIBS sappo_test_support sappo::render PNG::PNG)
