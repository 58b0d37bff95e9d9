# Reading and validating the formats, and the exact regions.
sappo_add_test(test_io SOURCES test_io.cpp LIBS sappo_test_support)
sappo_add_test(test_region SOURCES test_region.cpp LIBS sappo::coverage)
# The ring rule (no crossing, touching or folding back) against a brute force over every pair.
sappo_add_test(test_rings SOURCES test_rings.cpp LIBS sappo_test_support)
target_include_directories(test_rings PRIVATE ${PROJECT_SOURCE_DIR}/tests)
