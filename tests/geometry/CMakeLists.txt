# Reading and validating the formats, and the exact regions.
sappo_add_test(test_io SOURCES test_io.cpp LIBS sappo_test_support)
sappo_add_test(test_region SOURCES test_region.cpp LIBS sappo::coverage)
