# CGAL is slow to compile: it is confined to src/visibility.cpp.
sappo_add_library(coverage
  SOURCES src/hearing.cpp src/beam_profile.cpp src/visibility.cpp src/scene.cpp src/grid.cpp src/coverage_grid.cpp src/evaluate.cpp src/serving.cpp src/routes.cpp
          src/report.cpp src/line_of_sight.cpp
  PUBLIC_DEPS sappo::geometry
  PRIVATE_DEPS sappo::core CGAL::CGAL Boost::headers nlohmann_json::nlohmann_json)
# CGAL's arrangement iterators downcast a list node to the face type around it (a pattern of
# their own, Arrangement_2_iterators.h), which UndefinedBehaviorSanitizer's vptr check stops
# at on the first visibility polygon; the other checks stay on for this file too.
if(SAPPO_BUILD_FUZZERS)
  set_source_files_properties(src/visibility.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
