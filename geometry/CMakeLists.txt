sappo_add_library(geometry
  SOURCES src/beacon_reader.cpp src/floorplan.cpp src/floorplan_reader.cpp src/formats.cpp
          src/json_reader.cpp src/plan_reader.cpp src/region.cpp src/ring_checks.cpp src/walls.cpp
          src/writers.cpp src/text.cpp
  PRIVATE_DEPS nlohmann_json::nlohmann_json Polyclipping::polyclipping)
