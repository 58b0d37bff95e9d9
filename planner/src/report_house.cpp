// report.md's sections for a whole-house plan (SPEC §18): the summary with its evidence, the
// rooms with the beacons serving them, which beacon serves which room, and the curve of the
// share against the beacon count; and, in a per-room plan, the rooms the neighbours already
// bring to the target.
#include <algorithm>
#include <cmath>

#include "report_text.hpp"
#include "sappo/planner/planner.hpp"

namespace sappo::planner::detail {
namespace {

std::string id_list(const std::vector<std::string>& ids, const geometry::FloorPlan* rooms = nullptr) {
  std::string out;
  for (const auto& id : ids) {
    if (!out.empty()) out += ", ";
    out += rooms ? room_name(*rooms, id) : md_text(id);
  }
  return out.empty() ? "-" : out;
}

// The first count from which each further beacon adds less than 1 m² of localizable floor.
std::optional<std::size_t> diminishing_from(const std::vector<HouseCurvePoint>& curve) {
  std::optional<std::size_t> from;
  for (std::size_t i = curve.size(); i-- > 1;) {
    if (curve[i].localizable_m2 - curve[i - 1].localizable_m2 >= 1.0) break;
    from = curve[i - 1].beacons;
  }
  return from;
}

}  // namespace

void write_house_summary(std::ostream& md, const PlanResult& plan) {
  const HousePlan& h = plan.house_plan;
  const auto& o = plan.options;
  std::vector<std::string> missed;
  for (const auto& rp : plan.rooms) {
    if (!rp.target_met) missed.push_back(rp.id);
  }
  if (h.budget > 0) {
    md << "Planned for a budget of " << h.budget << " beacons (`sappo plan --budget " << h.budget
       << "`): the beacons go where they make the most floor localizable, every beacon of the house counting in every "
          "room.\n";
  } else {
    md << "Planned for the whole house at once (`sappo plan --house`): every beacon counts in every room it reaches, "
          "and the count is the fewest the search found that brings every room to the target.";
    if (plan.beacons.size() >= 2) {
      md << " The evidence: the best share found with " << plan.beacons.size() - 1 << " beacons is "
         << pct(h.best_with_one_fewer);
      if (!h.one_fewer_short.empty())
        md << ", which leaves " << id_list(h.one_fewer_short, &plan.floorplan) << " short";
      md << ".";
    }
    md << "\n";
  }
  if (h.kept > 0) {
    md << "\n"
       << h.kept << " beacons were already on the wall (`--keep`): they are kept as they are and marked "
       << "*kept*; the plan adds " << plan.beacons.size() - h.kept << " *new* ones.\n";
  }
  md << "\n";
  if (missed.empty()) {
    md << "Every room reaches the target counting every beacon of the house.\n";
  } else {
    md << "**Rooms that do not reach the target** (" << pct(o.target) << "), with at most " << o.max_per_room
       << " beacons on their walls and every beacon of the house: " << id_list(missed, &plan.floorplan)
       << ". The table gives how far each gets.\n";
  }
}

void write_house_rooms(std::ostream& md, const PlanResult& plan) {
  const auto& fp = plan.floorplan;
  const bool routes = plan.options.cover == PlannerOptions::Cover::routes;
  md << "\n## Rooms\n\n";
  md << "`on its walls`: the beacons mounted in the room; `served by`: every beacon that helps "
        "localize somewhere in it, wherever it hangs. The share counts every beacon of the house"
     << (routes ? ", over the room's circulation corridor (`--cover routes`).\n\n" : ".\n\n");
  md << "| room | on its walls | served by | localizable | p95 error |\n|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const RoomPlan& rp = plan.rooms[r];
    const auto& hr = plan.house.rooms[r];
    const std::string err = hr.expected_error_m.valid ? fixed(hr.expected_error_m.p95 * 1000.0, 1) + " mm" : "-";
    md << "| " << md_text(fp.rooms[r].name) << " (" << md_text(rp.id) << ") | " << rp.beacons.size() << " | "
       << rp.served_by.size() << " | " << pct(rp.fraction) << (rp.target_met ? "" : " (target missed)") << " | " << err
       << " |";
    if (!rp.note.empty()) md << " " << rp.note;
    md << "\n";
  }
}

void write_routes(std::ostream& md, const PlanResult& plan) {
  if (plan.routes.empty()) return;
  const auto& fp = plan.floorplan;
  md << "\n## Circulation routes\n\n";
  md << "`--cover routes`: the target applies to each room's corridor, its routes swept "
     << metres(fp.system.route_half_width_m)
     << " either side on the navigable floor. A room's routes join its open "
        "doorways the robot fits through, its stations and its centre (the point farthest from walls and furniture), "
        "each the shortest way on its floor; a floor plan's own `routes` replace them. ";
  md << fixed(plan.house.house_corridor.area_m2, 1) << " m² of corridors, "
     << pct(plan.house.house_corridor.localizable_fraction)
     << " localizable (the floor as a whole: " << pct(plan.house.house.localizable_fraction) << ").\n\n";
  md << "| room | corridor | localizable | routes |\n|---|---|---|---|\n";
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const auto& routes = plan.routes[r];
    const auto& c = plan.house.corridors[r];
    std::string list;
    for (const auto& route : routes.routes) {
      if (!list.empty()) list += "; ";
      list += (route.id.empty() ? md_text(route.from) + " – " + md_text(route.to) : md_text(route.id)) + " " +
              fixed(route.length_m, 2) + " m";
    }
    md << "| " << md_text(fp.rooms[r].name) << " | " << fixed(routes.corridor_m2, 2) << " m² | "
       << (c.area_m2 > 0 ? pct(c.localizable_fraction) : std::string("-")) << " | "
       << (list.empty() ? std::string("none: no open doorway the robot fits through, no station") : list) << " |\n";
  }
}

void write_serving(std::ostream& md, const PlanResult& plan) {
  md << "\n## Which beacons serve which rooms\n\n";
  md << "A beacon serves a room when some point of it is localizable with that beacon among those "
        "hearing it. A battery beacon wakes for every room it serves (the robot header's wake lists).\n\n";
  md << "| beacon | mounted in | serves |\n|---|---|---|\n";
  for (const auto& b : plan.beacons) {
    md << "| " << md_text(b.id) << (b.status == geometry::BeaconStatus::kept ? " (kept)" : "") << " | "
       << room_name(plan.floorplan, b.room) << " | " << id_list(b.serves, &plan.floorplan) << " |\n";
  }
  std::vector<std::string> idle;
  for (const auto& b : plan.beacons) {
    if (b.serves.empty()) idle.push_back(b.id);
  }
  if (!idle.empty())
    md << "\nBeacons that serve no room (kept ones the plan could not use): " << id_list(idle) << ".\n";
}

void write_house_curve(std::ostream& md, const PlanResult& plan) {
  const auto& curve = plan.house_plan.curve;
  if (curve.empty()) return;
  md << "\n## Beacons against localizable floor\n\n";
  md << "The plan's beacons added one at a time, each time the one that adds most localizable floor "
        "(`maps/house_curve.png`): what fewer of them would give, and the order to mount them in when "
        "they go up a few at a time.\n\n";
  md << "| beacons | localizable | m² | added |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const double added = i ? curve[i].localizable_m2 - curve[i - 1].localizable_m2 : curve[i].localizable_m2;
    md << "| " << curve[i].beacons << " | " << pct(curve[i].localizable_fraction) << " | "
       << fixed(curve[i].localizable_m2, 1) << " | " << fixed(added, 1) << " |\n";
  }
  if (const auto from = diminishing_from(curve)) {
    md << "\nFrom " << *from << " beacons on, each further beacon adds less than 1 m² of localizable floor.\n";
  } else {
    md << "\nEvery beacon adds at least 1 m² of localizable floor.\n";
  }
}

void write_neighbours_hint(std::ostream& md, const PlanResult& plan) {
  std::vector<std::string> covered;
  for (const auto& rp : plan.rooms) {
    if (rp.neighbours_share && *rp.neighbours_share >= plan.options.target) covered.push_back(rp.id);
  }
  md << "\nThis plan counts only each room's own beacons when it places them. ";
  if (covered.empty()) {
    md << "`sappo plan --house` plans the whole house at once, every beacon counting in every room it reaches.\n";
    return;
  }
  md << "These rooms already reach the target with their neighbours' beacons alone, so their own are "
        "not needed for them: "
     << id_list(covered, &plan.floorplan)
     << ". `sappo plan --house` plans the whole house at once, every beacon counting in every room it reaches, "
        "and needs fewer beacons.\n";
}

}  // namespace sappo::planner::detail
