find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sappo_test_support STATIC support.cpp)
target_link_libraries(sappo_test_support PUBLIC sappo::coverage nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(sappo_test_support PUBLIC
  SAPPO_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  SAPPO_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  SAPPO_BINARY="$<TARGET_FILE:sappo>")
add_dependencies(sappo_test_support sappo)
target_include_directories(sappo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

sappo_add_test(test_reference SOURCES test_reference.cpp LIBS sappo_test_support)
sappo_add_test(test_region SOURCES test_region.cpp LIBS sappo::coverage)
sappo_add_test(test_hand_cases SOURCES test_hand_cases.cpp LIBS sappo_test_support)
sappo_add_test(test_metamorphic SOURCES test_metamorphic.cpp LIBS sappo_test_support)
sappo_add_test(test_consistency SOURCES test_consistency.cpp LIBS sappo_test_support)
sappo_add_test(test_io SOURCES test_io.cpp LIBS sappo_test_support)
sappo_add_test(test_cli SOURCES test_cli.cpp LIBS sappo_test_support)

# A user's program built against `cmake --install`'s output.
add_test(NAME InstalledPackage.ExampleProgram
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/install-example -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example.cmake)
set_tests_properties(InstalledPackage.ExampleProgram PROPERTIES TIMEOUT 600)

# Each library's tests in the folder of its name.
foreach(area core coverage planner render firmware_config verification)
  add_subdirectory(${area})
endforeach()
