// The `sappo-plan` v1 reader (docs/spec.md §8): the floor plan and beacons it embeds by their
// own readers, the planner's findings kept as they are.
#include "sappo/geometry/plan_file.hpp"

#include "formats.hpp"

namespace sappo::geometry {
namespace {

using detail::check_format;
using detail::Node;
using detail::read_beacon_array;
using detail::read_floorplan;
using detail::run_loader;

}  // namespace

Result<PlanFile> parse_plan(std::string_view text, const std::string& source) {
  auto out = run_loader<PlanFile>(text, source, [&](const Node& root) {
    check_format(root, "sappo-plan");
    root.expect_object({"format", "version", "tool_version", "floorplan_file", "floorplan", "settings", "beacons",
                        "coverage", "rooms", "doorways", "house", "house_curve"});
    PlanFile plan;
    plan.floorplan = read_floorplan(root.at("floorplan"));
    plan.floorplan.source = source;
    plan.beacons = read_beacon_array(root.at("beacons"), plan.floorplan);
    if (auto v = root.find("floorplan_file")) plan.floorplan_file = v->string();
    if (auto v = root.find("tool_version")) plan.tool_version = v->string();
    // The findings are the planner's record for people; they are kept, not interpreted.
    if (auto v = root.find("settings")) plan.settings_json = v->json().dump();
    if (auto v = root.find("coverage")) plan.coverage_json = v->json().dump();
    if (auto v = root.find("rooms")) plan.rooms_json = v->json().dump();
    if (auto v = root.find("doorways")) plan.doorways_json = v->json().dump();
    if (auto v = root.find("house")) plan.house_json = v->json().dump();
    if (auto v = root.find("house_curve")) plan.house_curve_json = v->json().dump();
    return plan;
  });
  return out;
}

Result<PlanFile> load_plan(const std::string& path) { return detail::load_file<PlanFile>(path, parse_plan); }

}  // namespace sappo::geometry
