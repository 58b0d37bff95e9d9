# The fuzzers' seeds and every input they once found faulty (fuzz/crashes), replayed through the
# same harnesses without clang: a fixed crash stays fixed in every build.
sappo_add_test(test_fuzz_corpus SOURCES test_fuzz_corpus.cpp LIBS sappo_fuzz_harnesses sappo::sweethome sappo_test_support)
target_compile_definitions(test_fuzz_corpus PRIVATE SAPPO_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
