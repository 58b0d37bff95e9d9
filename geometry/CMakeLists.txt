sappo_add_library(geometry
  SOURCES src/floorplan.cpp src/io.cpp src/json_reader.cpp src/region.cpp src/ring_checks.cpp
          src/walls.cpp src/text.cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json Polyclipping::polyclipping)
