# The `sappo` command-line tool: one <name>_command.cpp per command, each registering itself.
# No library depends on this folder.
sappo_embed_text(HOUSE_SRC example_house ${PROJECT_SOURCE_DIR}/examples/house.json)
sappo_embed_text(HOUSE_BEACONS_SRC example_house_beacons ${PROJECT_SOURCE_DIR}/examples/house.beacons.json)

file(GLOB SAPPO_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_executable(sappo main.cpp common.cpp outputs.cpp plan_steps.cpp ${SAPPO_COMMAND_SOURCES} ${HOUSE_SRC} ${HOUSE_BEACONS_SRC})
target_include_directories(sappo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sappo PRIVATE sappo::coverage sappo::planner sappo::render sappo::firmware_config
                                    sappo::verification sappo::sweethome CLI11::CLI11)
target_compile_definitions(sappo PRIVATE SAPPO_VERSION="${PROJECT_VERSION}")
set_target_properties(sappo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
sappo_target_defaults(sappo)
install(TARGETS sappo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
