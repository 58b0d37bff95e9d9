# `sappo simulate` and `sappo verify` (docs/verify.md): what the replayed fixes show against the
# truth, and every malformed log refused.
sappo_add_test(test_verify SOURCES test_verify.cpp LIBS sappo::verification sappo_test_support LABELS slow)
sappo_add_test(test_verify_logs SOURCES test_verify_logs.cpp LIBS sappo::verification sappo_test_support)
# A noiseless log the test writes itself (its own paths, hearing and flights): every fix exact.
sappo_add_test(test_noiseless_replay SOURCES test_noiseless_replay.cpp LIBS sappo::verification sappo_test_support)
# Every reader on thousands of mutated example files: a value or a Diagnostic, never an exception.
sappo_add_test(test_fuzz_loaders SOURCES test_fuzz_loaders.cpp LIBS sappo::verification sappo_test_support)
# `sappo simulate --model beam` then `sappo verify --model beam`: a noiseless beam log of the
# example house fixed wherever the tool localizes it, but where the core is knowingly cautious.
sappo_add_test(test_beam_replay SOURCES test_beam_replay.cpp LIBS sappo::verification sappo_test_support LABELS slow)
sappo_add_test(test_zones_replay SOURCES test_zones_replay.cpp LIBS sappo::verification sappo_test_support LABELS slow)
sappo_add_test(test_streaming SOURCES test_streaming.cpp LIBS sappo::verification sappo_test_support)
# No usable fix more than 0.25 m off (issue 34): random walks on four layouts under every
# filter (SAPPO_LONG_RUN=1: the long run), and a log the test writes itself across the
# baselines of every two-beacon room.
sappo_add_test(test_gross_walks SOURCES test_gross_walks.cpp LIBS sappo::verification sappo_test_support LABELS slow)
sappo_add_test(test_mirror_lock SOURCES test_mirror_lock.cpp LIBS sappo::verification sappo_test_support)
