# The `sappo` command-line tool. Each cli/*_command.cpp registers one subcommand.
sappo_embed_text(HOUSE_SRC example_house ${PROJECT_SOURCE_DIR}/examples/house.json)
sappo_embed_text(HOUSE_BEACONS_SRC example_house_beacons ${PROJECT_SOURCE_DIR}/examples/house.beacons.json)

file(GLOB SAPPO_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_command.cpp)
add_executable(sappo cli/main.cpp cli/common.cpp ${SAPPO_COMMAND_SOURCES}
                     ${HOUSE_SRC} ${HOUSE_BEACONS_SRC})
target_include_directories(sappo PRIVATE cli)
target_link_libraries(sappo PRIVATE sappo::coverage CLI11::CLI11)
# Libraries of the later stages join the tool as their folders appear.
foreach(lib planner render firmware_config)
  if(TARGET sappo_${lib})
    target_link_libraries(sappo PRIVATE sappo::${lib})
  endif()
endforeach()
target_compile_definitions(sappo PRIVATE SAPPO_VERSION="${PROJECT_VERSION}")
set_target_properties(sappo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
sappo_target_defaults(sappo)
install(TARGETS sappo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
