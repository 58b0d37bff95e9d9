# Shared build rules, so that each folder's CMakeLists.txt says only what is particular to it.

# Warnings and floating-point rules for our own targets only (never for dependencies).
# -ffp-contract=off keeps golden numbers and PNG bytes identical across machines.
function(sappo_target_defaults target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -ffp-contract=off>
    # GCC 12 warns -Wrestrict inside libstdc++ for `"literal" + std::string` (GCC bug 105329).
    $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
  if(SAPPO_WERROR)
    target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
  endif()
endfunction()

# sappo_add_library(<folder> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds sappo_<folder> (alias sappo::<folder>) from <folder>/src, with public headers in
# <folder>/include/sappo/<folder>/ installed under include/sappo/<folder>/.
function(sappo_add_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target sappo_${folder})
  add_library(${target} ${ARG_SOURCES})
  add_library(sappo::${folder} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  sappo_target_defaults(${target})
  install(TARGETS ${target} EXPORT sappoTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/sappo/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sappo)
endfunction()

# Turns a data file into a C++ source defining `const char* <symbol>()` returning its text,
# so that built-in examples travel inside the binary. The generated file lives in the build tree.
function(sappo_embed_text out_var symbol input)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded_${symbol}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding ${input}")
  set(${out_var} ${output} PARENT_SCOPE)
endfunction()

# sappo_add_test(<name> SOURCES ... LIBS ... [LABELS ...]): one GoogleTest executable, its
# tests run by CTest, each with the labels given (e.g. slow).
function(sappo_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  sappo_target_defaults(${name})
  if(ARG_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

function(sappo_install_package)
  include(CMakePackageConfigHelpers)
  set(cfgdir ${CMAKE_INSTALL_LIBDIR}/cmake/sappo)
  install(EXPORT sappoTargets NAMESPACE sappo:: DESTINATION ${cfgdir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sappoConfig.cmake.in
    ${PROJECT_BINARY_DIR}/sappoConfig.cmake INSTALL_DESTINATION ${cfgdir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/sappoConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/sappoConfig.cmake ${PROJECT_BINARY_DIR}/sappoConfigVersion.cmake
                ${PROJECT_SOURCE_DIR}/cmake/FindPolyclipping.cmake ${PROJECT_SOURCE_DIR}/cmake/FindLibzip.cmake
          DESTINATION ${cfgdir})
endfunction()
