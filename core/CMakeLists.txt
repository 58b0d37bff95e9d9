# The portable localization core: header-only C++17, no heap, no exceptions, no dependencies
# (not even the C++ standard library). The robot compiles these very headers (sappo firmware
# writes them out); the tool runs them in double.
file(GLOB SAPPO_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/sappo/core/*.hpp)
set(SAPPO_CORE_HEADERS ${SAPPO_CORE_HEADERS} PARENT_SCOPE)
add_library(sappo_core INTERFACE)
add_library(sappo::core ALIAS sappo_core)
set_target_properties(sappo_core PROPERTIES EXPORT_NAME core)
target_include_directories(sappo_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sappo_core INTERFACE cxx_std_17)
install(TARGETS sappo_core EXPORT sappoTargets)
install(DIRECTORY include/sappo/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sappo)
