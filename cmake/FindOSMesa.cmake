# Finds Mesa's off-screen renderer (Debian package libosmesa6-dev) and defines the imported
# target OSMesa::OSMesa. libOSMesa exports the whole GL API itself: link it instead of libGL,
# never beside it, or two GL dispatch tables compete for the same symbols.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PC_OSMesa QUIET osmesa)
endif()
find_path(OSMesa_INCLUDE_DIR NAMES GL/osmesa.h HINTS ${PC_OSMesa_INCLUDE_DIRS})
find_library(OSMesa_LIBRARY NAMES OSMesa HINTS ${PC_OSMesa_LIBRARY_DIRS})
set(OSMesa_VERSION ${PC_OSMesa_VERSION})
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OSMesa
  REQUIRED_VARS OSMesa_LIBRARY OSMesa_INCLUDE_DIR
  VERSION_VAR OSMesa_VERSION)
if(OSMesa_FOUND AND NOT TARGET OSMesa::OSMesa)
  add_library(OSMesa::OSMesa UNKNOWN IMPORTED)
  set_target_properties(OSMesa::OSMesa PROPERTIES
    IMPORTED_LOCATION "${OSMesa_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OSMesa_INCLUDE_DIR}")
endif()
mark_as_advanced(OSMesa_INCLUDE_DIR OSMesa_LIBRARY)
