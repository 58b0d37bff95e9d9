# The localization core on its own: its models (ranging, apothems, trilateration, filters)
# and the Localizer, cycle by cycle.
sappo_add_test(test_core_models SOURCES test_core_models.cpp LIBS sappo::core GTest::gtest)
# The Localizer, by concern, with the shared bench in localizer_support.hpp.
sappo_add_test(test_core_localizer
               SOURCES test_core_roots.cpp test_core_gates.cpp test_core_motion.cpp test_core_echoes.cpp
               LIBS sappo::core GTest::gtest)
target_include_directories(test_core_localizer PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # random.hpp
# The core's hearing rule against the host's on the random scenes of tests/coverage, through
# the headers' own conversion of a plan.
sappo_add_test(test_core_hearing SOURCES test_core_hearing.cpp LIBS sappo::firmware_config sappo_test_scenes GTest::gtest)
# The same under the beam link model, default and random links: the hosts's polar profiles
# take most of its 20 s.
sappo_add_test(test_core_hearing_beam SOURCES test_core_hearing_beam.cpp
               LIBS sappo::firmware_config sappo_test_scenes GTest::gtest LABELS slow)
# The beam link model's formulas (SPEC §14).
sappo_add_test(test_core_beam SOURCES test_core_beam.cpp LIBS sappo::core GTest::gtest)
