# The generator of random scenes and the point-by-point reference, shared by the differential
# tests here and in the other folders (the robot's hearing rule, the planner).
add_library(sappo_test_scenes STATIC scene_generator.cpp differential.cpp)
target_link_libraries(sappo_test_scenes PUBLIC sappo::coverage nlohmann_json::nlohmann_json)
target_include_directories(sappo_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
sappo_target_defaults(sappo_test_scenes)

sappo_add_test(test_differential SOURCES test_differential.cpp LIBS sappo_test_support sappo_test_scenes LABELS slow)

# The engine against the seed's numbers, hand-worked cases, symmetries and ray casting.
sappo_add_test(test_reference SOURCES test_reference.cpp LIBS sappo_test_support)
sappo_add_test(test_hand_cases SOURCES test_hand_cases.cpp LIBS sappo_test_support)
sappo_add_test(test_metamorphic SOURCES test_metamorphic.cpp LIBS sappo_test_support)
sappo_add_test(test_consistency SOURCES test_consistency.cpp LIBS sappo_test_support)
# The beam link model (SPEC §14): its regions against a polar integration, the sector as a brick wall.
sappo_add_test(test_beam SOURCES test_beam.cpp LIBS sappo_test_support)

# The long run, by hand: differential_run --scenes 5000 --first 100000
add_executable(differential_run differential_run.cpp)
target_link_libraries(differential_run PRIVATE sappo_test_scenes)
sappo_target_defaults(differential_run)

# The per-room grid against a dense grid over the whole house, and its limits.
sappo_add_test(test_room_grid SOURCES test_room_grid.cpp LIBS sappo_test_support sappo_test_scenes)
target_include_directories(test_room_grid PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The navigable floor against the strips around each wall it replaced (cost linear in walls).
sappo_add_test(test_navigable SOURCES test_navigable.cpp LIBS sappo_test_support sappo_test_scenes)
