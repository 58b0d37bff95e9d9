# The planner library: candidate spaces, the room objective, the NLopt search.
sappo_add_library(planner
  SOURCES src/beacon_ids.cpp src/bill_of_materials.cpp src/candidates.cpp src/doorways.cpp
          src/evaluator.cpp src/plan_json.cpp src/planner.cpp src/power.cpp src/report.cpp
          src/room_plan.cpp src/room_search.cpp src/update_rates.cpp src/report_house.cpp
          src/house_cells.cpp src/house_state.cpp src/house_pool.cpp src/house_search.cpp src/house_refine.cpp
          src/house_plan.cpp
  PUBLIC_DEPS sappo::coverage
  PRIVATE_DEPS ${SAPPO_NLOPT} nlohmann_json::nlohmann_json)
