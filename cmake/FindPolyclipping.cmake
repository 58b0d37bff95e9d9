# Finds Angus Johnson's Clipper 6 (Debian package libpolyclipping-dev) and defines
# the imported target Polyclipping::polyclipping.
find_path(Polyclipping_INCLUDE_DIR NAMES polyclipping/clipper.hpp)
find_library(Polyclipping_LIBRARY NAMES polyclipping)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Polyclipping
  REQUIRED_VARS Polyclipping_LIBRARY Polyclipping_INCLUDE_DIR)
if(Polyclipping_FOUND AND NOT TARGET Polyclipping::polyclipping)
  add_library(Polyclipping::polyclipping UNKNOWN IMPORTED)
  set_target_properties(Polyclipping::polyclipping PROPERTIES
    IMPORTED_LOCATION "${Polyclipping_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Polyclipping_INCLUDE_DIR}")
endif()
mark_as_advanced(Polyclipping_INCLUDE_DIR Polyclipping_LIBRARY)
