// What a plan tells people: plan.json (docs/spec.md §8) and report.md for the installer, with
// battery life (power.hpp), the update rates (update_rates.hpp) and the bill of materials.
#pragma once

#include "sappo/geometry/result.hpp"

#include <string>
#include <vector>

#include "sappo/geometry/plan_file.hpp"
#include "sappo/planner/planner.hpp"
#include "sappo/planner/power.hpp"
#include "sappo/planner/update_rates.hpp"

namespace sappo::planner {

struct PlanOutputs {
  std::string plan_json;
  std::string report_md;
  std::string beacons_json;
};

// The same house planned under the other hearing model (SPEC §14), for the report's comparison:
// per room, each plan's beacon count and each plan's localizable share (every beacon of the
// house working) judged by the other model.
struct ModelComparison {
  struct Room {
    std::string id;
    std::size_t beacons[2] = {0, 0};  // [sector, beam]
    bool target_met[2] = {false, false};
    double share[2][2] = {{0, 0}, {0, 0}};  // share[plan made under][judged by], sector = 0
  };
  std::vector<Room> rooms;
  double house_share[2][2] = {{0, 0}, {0, 0}};
};
// `a` and `b` are the same house planned under the two models (either order).
ModelComparison compare_models(const PlanResult& a, const PlanResult& b);

// Everything sappo plan writes about the plan itself (maps and firmware come from their own
// stages). `floorplan_file` is recorded as given; `tool_version` names the tool.
PlanOutputs plan_outputs(const PlanResult& plan, const std::string& floorplan_file, const std::string& tool_version,
                         const PowerModel& power, const ModelComparison* comparison = nullptr);

// The PlanFile (as sappo-plan v1 reads back) for a result.
geometry::PlanFile plan_file(const PlanResult& plan, const std::string& floorplan_file,
                             const std::string& tool_version);

}  // namespace sappo::planner
