# The planner library: candidate spaces, the room objective, the NLopt search.
sappo_add_library(planner
  SOURCES src/candidates.cpp src/evaluator.cpp src/planner.cpp src/report.cpp
  PUBLIC_DEPS sappo::coverage
  PRIVATE_DEPS ${SAPPO_NLOPT} nlohmann_json::nlohmann_json)

# The `sappo` command-line tool. Each cli/*_command.cpp registers one subcommand.
sappo_embed_text(HOUSE_SRC example_house ${PROJECT_SOURCE_DIR}/examples/house.json)
sappo_embed_text(HOUSE_BEACONS_SRC example_house_beacons ${PROJECT_SOURCE_DIR}/examples/house.beacons.json)

file(GLOB SAPPO_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_command.cpp)
# A command of a later stage joins only when that stage's library is built.
set(command_stage_render render)
set(command_stage_firmware firmware_config)
set(command_stage_simulate firmware_config)
set(command_stage_verify firmware_config)
foreach(source IN LISTS SAPPO_COMMAND_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  string(REPLACE "_command" "" name ${name})
  if(DEFINED command_stage_${name} AND NOT TARGET sappo_${command_stage_${name}})
    list(REMOVE_ITEM SAPPO_COMMAND_SOURCES ${source})
  endif()
endforeach()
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
# Commands that also draw when the render stage is built (verify's pictures) ask this.
if(TARGET sappo_render)
  target_compile_definitions(sappo PRIVATE SAPPO_WITH_RENDER=1)
else()
  target_compile_definitions(sappo PRIVATE SAPPO_WITH_RENDER=0)
endif()
if(TARGET sappo_firmware_config)
  target_compile_definitions(sappo PRIVATE SAPPO_WITH_FIRMWARE=1)
else()
  target_compile_definitions(sappo PRIVATE SAPPO_WITH_FIRMWARE=0)
endif()
set_target_properties(sappo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
sappo_target_defaults(sappo)
install(TARGETS sappo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
