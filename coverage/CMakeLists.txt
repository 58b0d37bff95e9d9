# CGAL is slow to compile: it is confined to src/visibility.cpp.
sappo_add_library(coverage
  SOURCES src/hearing.cpp src/beam_profile.cpp src/visibility.cpp src/scene.cpp src/grid.cpp src/coverage_grid.cpp src/evaluate.cpp
          src/report.cpp src/line_of_sight.cpp
  PUBLIC_DEPS sappo::geometry
  PRIVATE_DEPS sappo::core CGAL::CGAL Boost::headers nlohmann_json::nlohmann_json)
