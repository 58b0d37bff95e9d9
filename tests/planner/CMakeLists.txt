sappo_add_test(test_planner SOURCES test_candidates.cpp test_planner.cpp
               LIBS sappo_test_support sappo::planner LABELS slow)
sappo_add_test(test_planner_metamorphic SOURCES test_planner_metamorphic.cpp
               LIBS sappo_test_support sappo_test_scenes sappo::planner LABELS slow)
# The house planner's internal state against the coverage engine (its headers are private).
sappo_add_test(test_house_planner SOURCES test_house_cells.cpp
               LIBS sappo_test_support sappo_test_scenes sappo::planner)
target_include_directories(test_house_planner PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
sappo_add_test(test_house_plan SOURCES test_house_plan.cpp
               LIBS sappo_test_support sappo::planner sappo::sweethome LABELS slow)
