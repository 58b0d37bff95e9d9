# The `sappo` command-line tool. (The planner library joins this folder with the planner.)
sappo_embed_text(HOUSE_SRC example_house ${PROJECT_SOURCE_DIR}/examples/house.json)
sappo_embed_text(HOUSE_BEACONS_SRC example_house_beacons ${PROJECT_SOURCE_DIR}/examples/house.beacons.json)

add_executable(sappo cli/main.cpp cli/common.cpp cli/coverage_command.cpp
                     ${HOUSE_SRC} ${HOUSE_BEACONS_SRC})
target_include_directories(sappo PRIVATE cli)
target_link_libraries(sappo PRIVATE sappo::coverage CLI11::CLI11)
target_compile_definitions(sappo PRIVATE SAPPO_VERSION="${PROJECT_VERSION}")
set_target_properties(sappo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
sappo_target_defaults(sappo)
install(TARGETS sappo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
