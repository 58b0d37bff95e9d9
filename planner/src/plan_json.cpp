// The plan file (plan.json) for a planner's result: the floor plan and beacons as planned,
// the settings and the findings.
#include "sappo/planner/report.hpp"

#include <nlohmann/json.hpp>

#include "rounding.hpp"

namespace sappo::planner {
namespace {

using detail::round_to;
using ordered_json = nlohmann::ordered_json;

// A whole-house plan's record (SPEC §18): its mode, the search's size and the evidence.
ordered_json house_json(const PlanResult& plan) {
  const HousePlan& h = plan.house_plan;
  ordered_json house;
  house["mode"] = h.budget > 0 ? "budget" : "house";
  if (h.budget > 0) house["budget"] = h.budget;
  house["beacons"] = plan.beacons.size();
  house["kept"] = h.kept;
  house["candidates"] = h.candidates;
  house["rounds"] = h.rounds;
  house["evaluations"] = h.evaluations;
  if (!plan.routes.empty()) {
    house["corridor_m2"] = round_to(h.corridor_m2, 1e-6);
    house["corridor_localizable_fraction"] = round_to(h.corridor_share, 1e-6);
  }
  if (h.budget == 0 && plan.beacons.size() >= 2) {
    house["best_with_one_fewer"] = {{"beacons", plan.beacons.size() - 1},
                                    {"localizable_fraction", round_to(h.best_with_one_fewer, 1e-6)},
                                    {"rooms_short", h.one_fewer_short}};
  }
  return house;
}

ordered_json curve_json(const std::vector<HouseCurvePoint>& curve) {
  ordered_json out = ordered_json::array();
  for (const auto& point : curve) {
    out.push_back({{"beacons", point.beacons},
                   {"localizable_fraction", round_to(point.localizable_fraction, 1e-6)},
                   {"localizable_m2", round_to(point.localizable_m2, 1e-6)}});
  }
  return out;
}

ordered_json routes_json(const coverage::RoomRoutes& routes) {
  ordered_json list = ordered_json::array();
  for (const auto& route : routes.routes) {
    ordered_json rj;
    if (!route.id.empty()) rj["id"] = route.id;
    rj["from"] = route.from;
    rj["to"] = route.to;
    rj["length_m"] = round_to(route.length_m, 1e-6);
    ordered_json points = ordered_json::array();
    for (const auto& p : route.points) points.push_back({round_to(p.x, 1e-6), round_to(p.y, 1e-6)});
    rj["points"] = std::move(points);
    list.push_back(std::move(rj));
  }
  return list;
}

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
  if (plan.house_plan.enabled) {
    settings["house"] = true;
    if (o.budget > 0) settings["budget"] = o.budget;
    settings["house_spacing_m"] = o.house_spacing_m;
    settings["house_yaw_step_deg"] = o.house_yaw_step_deg;
    settings["house_rounds_per_room"] = o.house_rounds_per_room;
    settings["house_max_rounds"] = o.house_max_rounds;
    settings["house_refine_evals"] = o.house_refine_evals;
  }
  settings["cover"] = o.cover == PlannerOptions::Cover::routes ? "routes" : "area";
  if (!o.keep.empty()) settings["kept"] = o.keep.size();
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
    j["served_by"] = rp.served_by;
    j["target_met"] = rp.target_met;
    j["localizable_fraction"] = round_to(rp.fraction, 1e-6);
    j["localizable_fraction_house"] = round_to(plan.house.rooms[r].localizable_fraction, 1e-6);
    if (!plan.house_plan.enabled) {
      j["best_with_one_fewer"] = round_to(rp.best_with_one_fewer, 1e-6);
      ordered_json by_count = ordered_json::array();
      for (double f : rp.best_by_count) by_count.push_back(round_to(f, 1e-6));
      j["best_by_count"] = by_count;
      if (rp.neighbours_share) j["localizable_fraction_neighbours"] = round_to(*rp.neighbours_share, 1e-6);
    }
    if (!plan.routes.empty()) {
      j["corridor_m2"] = round_to(plan.routes[r].corridor_m2, 1e-6);
      j["routes"] = routes_json(plan.routes[r]);
    }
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
  if (plan.house_plan.enabled) {
    file.house_json = house_json(plan).dump();
    file.house_curve_json = curve_json(plan.house_plan.curve).dump();
  }
  return file;
}

}  // namespace sappo::planner
