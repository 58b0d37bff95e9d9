# The fuzz harnesses (harnesses.hpp). The library builds with the tests too, whose replay of
# the kept inputs (tests/fuzz) needs no clang; the libFuzzer programs build only with
# SAPPO_BUILD_FUZZERS, under clang with AddressSanitizer and UndefinedBehaviorSanitizer.
add_library(sappo_fuzz_harnesses STATIC harnesses.cpp house_from_bytes.cpp)
target_include_directories(sappo_fuzz_harnesses PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sappo_fuzz_harnesses PUBLIC sappo::geometry sappo::coverage sappo::verification sappo::sweethome)
target_compile_definitions(sappo_fuzz_harnesses PRIVATE SAPPO_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}")
sappo_target_defaults(sappo_fuzz_harnesses)

if(NOT SAPPO_BUILD_FUZZERS)
  return()
endif()

set(SAPPO_FUZZ_SECONDS 60 CACHE STRING "How long CTest runs each fuzzer, in seconds")
set(invalid_seeds ${CMAKE_CURRENT_BINARY_DIR}/invalid_seeds)
execute_process(COMMAND ${CMAKE_COMMAND} -DCORPUS=${PROJECT_SOURCE_DIR}/tests/data/invalid_inputs.json
                        -DOUT=${invalid_seeds} -P ${PROJECT_SOURCE_DIR}/cmake/FuzzSeeds.cmake
                COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/invalid_inputs.json)

set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
set(examples ${PROJECT_SOURCE_DIR}/examples)
set(seeds_floorplan ${examples} ${invalid_seeds}/floorplan)
set(seeds_beacons ${examples} ${invalid_seeds}/beacons)
set(seeds_plan ${seeds}/plan)
set(seeds_coverage ${seeds}/coverage)
set(seeds_log ${seeds}/log)
set(seeds_path ${seeds}/path)
set(seeds_home ${seeds}/home)
set(dict_floorplan json.dict)
set(dict_beacons json.dict)
set(dict_plan json.dict)
set(dict_coverage json.dict)
set(dict_log csv.dict)
set(dict_path csv.dict)
set(dict_home xml.dict)

add_custom_target(sappo_fuzzers)
set(seed 1)
foreach(h floorplan beacons plan log path coverage home)
  add_executable(fuzz_${h} entry.cpp)
  target_compile_definitions(fuzz_${h} PRIVATE SAPPO_FUZZ_HARNESS="${h}")
  target_link_libraries(fuzz_${h} PRIVATE sappo_fuzz_harnesses)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  sappo_target_defaults(fuzz_${h})
  add_dependencies(sappo_fuzzers fuzz_${h})
  # The corpus grows in the build tree; the inputs once found faulty stay in crashes/<h>.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${h})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${h})
  file(MAKE_DIRECTORY ${corpus} ${artifacts})
  set(kept)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${h})
    set(kept ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${h})
  endif()
  # A fixed seed per harness keeps a CI run repeatable; the long runs before a release use others.
  add_test(NAME fuzz.${h}
           COMMAND fuzz_${h} -max_total_time=${SAPPO_FUZZ_SECONDS} -seed=${seed} -timeout=30
                   -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${dict_${h}} -artifact_prefix=${artifacts}/
                   ${corpus} ${seeds_${h}} ${kept})
  math(EXPR timeout "${SAPPO_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(fuzz.${h} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  math(EXPR seed "${seed} + 1")
endforeach()
