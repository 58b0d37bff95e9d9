# Sweet Home 3D homes in and out (docs/spec.md §13): libzip for the .sh3d archive, pugixml for
# its Home.xml, the geometry library's regions for the rooms' boolean operations.
sappo_add_library(sweethome
  SOURCES src/archive.cpp src/export.cpp src/furniture.cpp src/home_xml.cpp src/import.cpp
          src/openings.cpp src/rooms.cpp
  PUBLIC_DEPS sappo::geometry
  PRIVATE_DEPS Libzip::zip pugixml::pugixml)
