sappo_add_test(test_planner SOURCES test_candidates.cpp test_planner.cpp
               LIBS sappo_test_support sappo::planner LABELS slow)
sappo_add_test(test_planner_metamorphic SOURCES test_planner_metamorphic.cpp
               LIBS sappo_test_support sappo_test_scenes sappo::planner LABELS slow)
