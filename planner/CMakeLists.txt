# The planner library: candidate spaces, the room objective, the NLopt search.
sappo_add_library(planner
  SOURCES src/candidates.cpp src/evaluator.cpp src/planner.cpp src/report.cpp
  PUBLIC_DEPS sappo::coverage
  PRIVATE_DEPS ${SAPPO_NLOPT} nlohmann_json::nlohmann_json)
