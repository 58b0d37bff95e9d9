find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sappo_test_support STATIC support.cpp)
target_link_libraries(sappo_test_support PUBLIC sappo::coverage nlohmann_json::nlohmann_json GTest::gtest)
target_compile_definitions(sappo_test_support PUBLIC
  SAPPO_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
  SAPPO_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  SAPPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAPPO_BINARY="$<TARGET_FILE:sappo>")
add_dependencies(sappo_test_support sappo)
target_include_directories(sappo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# A user's program built against `cmake --install`'s output.
add_test(NAME InstalledPackage.ExampleProgram
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/install-example -P ${CMAKE_CURRENT_SOURCE_DIR}/install_example.cmake)
set_tests_properties(InstalledPackage.ExampleProgram PROPERTIES TIMEOUT 600)

# Each folder's tests in the folder of its name; tests that take seconds carry the label
# `slow` (ctest -LE slow skips them, CI runs everything).
foreach(area core geometry coverage planner render firmware_config verification cli sweethome fuzz)
  add_subdirectory(${area})
endforeach()
