// The plan file (plan.json) for a planner's result: the floor plan and beacons as planned,
// the settings and the findings.
#include "sappo/planner/report.hpp"

#include <nlohmann/json.hpp>

#include "rounding.hpp"

namespace sappo::planner {
namespace {

using detail::round_to;
using ordered_json = nlohmann::ordered_json;

}  // namespace

geometry::PlanFile plan_file(const PlanResult& plan, const std::string& floorplan_file,
                             const std::string& tool_version) {
  geometry::PlanFile file;
  file.floorplan = plan.floorplan;
  file.beacons = plan.beacons;
  file.floorplan_file = floorplan_file;
  file.tool_version = tool_version;
  const auto& o = plan.options;
  ordered_json settings;
  settings["target"] = o.target;
  settings["max_per_room"] = o.max_per_room;
  settings["seed"] = o.seed;
  settings["arcs_deg"] = o.arcs;
  settings["simplified"] = o.simplified;
  if (o.include_outdoor) settings["include_outdoor"] = true;
  settings["criterion"] = o.simplified ? "covered-2" : "localizable";
  settings["search_cell_m"] = o.search_cell_m;
  settings["final_cell_m"] = o.final_cell_m;
  settings["global_evals_per_dim"] = o.global_evals_per_dim;
  settings["local_evals_per_dim"] = o.local_evals_per_dim;
  settings["seed_combinations"] = o.seed_combinations;
  file.settings_json = settings.dump();
  file.coverage_json = coverage::to_json(plan.house);
  ordered_json rooms = ordered_json::array();
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const RoomPlan& rp = plan.rooms[r];
    ordered_json j;
    j["id"] = rp.id;
    j["beacons"] = rp.beacons.size();
    ordered_json ids = ordered_json::array();
    int mains = 0;
    for (const auto& b : rp.beacons) {
      ids.push_back(b.id);
      mains += b.power == geometry::Power::mains;
    }
    j["beacon_ids"] = ids;
    j["mains"] = mains;
    j["battery"] = static_cast<int>(rp.beacons.size()) - mains;
    j["target_met"] = rp.target_met;
    j["localizable_fraction"] = round_to(rp.fraction, 1e-6);
    j["localizable_fraction_house"] = round_to(plan.house.rooms[r].localizable_fraction, 1e-6);
    j["best_with_one_fewer"] = round_to(rp.best_with_one_fewer, 1e-6);
    ordered_json by_count = ordered_json::array();
    for (double f : rp.best_by_count) by_count.push_back(round_to(f, 1e-6));
    j["best_by_count"] = by_count;
    j["p95_hdop"] = round_to(rp.p95_hdop, 1e-4);
    j["evaluations"] = rp.evaluations;
    if (!rp.note.empty()) j["note"] = rp.note;
    rooms.push_back(std::move(j));
  }
  file.rooms_json = rooms.dump();
  ordered_json doors = ordered_json::array();
  for (const auto& d : plan.doorways) {
    ordered_json j;
    j["id"] = d.id;
    j["rooms"] = {d.rooms[0], d.rooms[1]};
    j["samples"] = d.samples;
    j["localizable_share"] = round_to(d.localizable_share, 1e-6);
    j["beacons_heard"] = {d.min_heard, d.max_heard};
    j["worst_hdop"] = round_to(d.worst_hdop, 1e-4);
    doors.push_back(std::move(j));
  }
  file.doorways_json = doors.dump();
  return file;
}

}  // namespace sappo::planner
