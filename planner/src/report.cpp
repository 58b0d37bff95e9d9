#include "sappo/planner/report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "bill_of_materials.hpp"
#include "report_text.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/planner/candidates.hpp"

namespace sappo::planner {
namespace {

using detail::fixed;
using detail::md_text;
using detail::metres;
using detail::pct;
using detail::room_name;

double nearest_outlet(const FloorPlan& plan, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : plan.outlets) best = std::min(best, geometry::distance(o, p));
  return best;
}

void write_room_summary(std::ostream& md, const PlanResult& plan) {
  const auto& o = plan.options;
  std::vector<std::string> missed;
  for (const auto& rp : plan.rooms) {
    if (!rp.target_met) missed.push_back(md_text(rp.id));
  }
  if (missed.empty()) {
    md << "Every room reaches the target with its own beacons.\n";
  } else {
    md << "**Rooms that do not reach the target** with up to " << o.max_per_room << " beacons of their own:";
    for (const auto& id : missed) md << " " << id;
    md << ". Their best layout is listed; see the table for how far it gets.\n";
  }
}

void write_rooms(std::ostream& md, const PlanResult& plan) {
  const FloorPlan& fp = plan.floorplan;
  md << "\n## Rooms\n\n";
  md << "`own`: the room's beacons alone (what the planner optimised); `house`: with the "
        "neighbours' beacons heard through open doors.\n\n";
  md << "| room | beacons | localizable (own) | localizable (house) | p95 error | best with one fewer |\n";
  md << "|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const RoomPlan& rp = plan.rooms[r];
    const auto& hr = plan.house.rooms[r];
    const std::string err = hr.expected_error_m.valid ? fixed(hr.expected_error_m.p95 * 1000.0, 1) + " mm" : "-";
    md << "| " << md_text(fp.rooms[r].name) << " (" << md_text(rp.id) << ") | " << rp.beacons.size()
       << (rp.target_met ? "" : " (target missed)") << " | " << pct(rp.fraction) << " | "
       << pct(hr.localizable_fraction) << " | " << err << " | ";
    if (rp.beacons.size() >= 2) {
      md << pct(rp.best_with_one_fewer) << " with " << rp.beacons.size() - 1;
    } else {
      md << "-";
    }
    md << " |";
    if (!rp.note.empty()) md << " " << rp.note;
    md << "\n";
  }
  md << "\n`best with one fewer` is the best share the search found with one beacon less: "
        "the evidence that the count is the smallest that reaches the target. One beacon "
        "never localizes anything: two ranges are needed.\n";
}

void write_two_beacons(std::ostream& md, const PlanResult& plan) {
  const FloorPlan& fp = plan.floorplan;
  const auto& sys = fp.system;
  const auto& o = plan.options;
  md << "\n## Two beacons per room?\n\n";
  coverage::Beacon typical;
  typical.z = sys.beacon_height_m;
  typical.cone_deg = sys.cone_deg;
  typical.tilt_deg = sys.tilt_deg;
  typical.range_m = sys.range_m;
  const double blind = coverage::blind_radius(typical, sys);
  md << "The seed expects two wall beacons to cover most rooms (§6.1-6.2), counting the area "
        "heard by two beacons in a model without the height difference between beacons and "
        "robot. This plan counts what the robot can actually be localized on";
  if (o.simplified) {
    md << " in that same simplified model.\n\n";
  } else {
    md << ": " << (blind > 0.0 ? "the " + fixed(blind, 2) + " m blind zone under each beacon, " : std::string())
       << "the robot's size, mirror ambiguity and HDOP all take their share.\n\n";
  }
  md << "| room | best share with 2 beacons | beacons planned |\n|---|---|---|\n";
  std::size_t two_enough = 0;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const RoomPlan& rp = plan.rooms[r];
    const double two = rp.best_by_count.size() >= 2 ? rp.best_by_count[1] : 0.0;
    if (rp.target_met && rp.beacons.size() <= 2) ++two_enough;
    md << "| " << md_text(fp.rooms[r].name) << " | " << (rp.best_by_count.size() >= 2 ? pct(two) : std::string("-"))
       << " | " << rp.beacons.size() << " |\n";
  }
  md << "\n" << two_enough << " of " << plan.rooms.size() << " rooms reach the target with two beacons.\n";
}

void write_comparison(std::ostream& md, const PlanResult& plan, const ModelComparison& comparison) {
  const FloorPlan& fp = plan.floorplan;
  const auto& sys = fp.system;
  auto name = [&](const std::string& id) { return room_name(fp, id); };
  md << "\n## Sector and beam models\n\n";
  md << "The same house planned under both hearing models (the seed's sector, SPEC §3, and "
        "the beam link model, SPEC §14), and each plan judged by the other model: the "
        "localizable share of the room with every beacon of the house working.\n\n";
  md << "| room | beacons (sector) | beacons (beam) | sector plan, judged by sector | by beam | "
        "beam plan, judged by beam | by sector |\n|---|---|---|---|---|---|---|\n";
  std::size_t totals[2] = {0, 0};
  for (const auto& r : comparison.rooms) {
    totals[0] += r.beacons[0];
    totals[1] += r.beacons[1];
    md << "| " << name(r.id) << " | " << r.beacons[0] << (r.target_met[0] ? "" : " (target missed)") << " | "
       << r.beacons[1] << (r.target_met[1] ? "" : " (target missed)") << " | " << pct(r.share[0][0]) << " | "
       << pct(r.share[0][1]) << " | " << pct(r.share[1][1]) << " | " << pct(r.share[1][0]) << " |\n";
  }
  const auto& h = comparison.house_share;
  md << "| house | " << totals[0] << " | " << totals[1] << " | " << pct(h[0][0]) << " | " << pct(h[0][1]) << " | "
     << pct(h[1][1]) << " | " << pct(h[1][0]) << " |\n";
  md << "\nThis plan was made under the **" << geometry::to_string(sys.hearing_model)
     << "** model. The beam model's "
        "parameters are a model, not a measurement (docs/beam.md says how to measure them).\n";
}

void write_mounting_list(std::ostream& md, const PlanResult& plan) {
  const FloorPlan& fp = plan.floorplan;
  md << "\n## Mounting list\n\n";
  md << "Heights are from the floor to the receivers. Facing is the middle of the arc, in "
        "degrees counter-clockwise from east (x), with the compass point.\n\n";
  for (const auto& b : plan.beacons) {
    const auto room = static_cast<std::size_t>(fp.room_index(b.room));
    const std::string status = b.status == geometry::BeaconStatus::kept    ? " (kept: already on the wall)"
                               : b.status == geometry::BeaconStatus::added ? " (new)"
                                                                           : "";
    md << "- **" << md_text(b.id) << "**" << status << ", " << md_text(fp.rooms[room].name) << ", "
       << describe_wall_position(fp, room, b.position()) << ", " << metres(b.z) << " high, facing "
       << fixed(b.yaw_deg, 1) << "° (" << compass_point(b.yaw_deg, fp.north()) << "), " << fixed(b.arc_deg, 0)
       << "° arc, " << (b.power == geometry::Power::mains ? "mains" : "battery") << ". At (" << fixed(b.x, 3) << ", "
       << fixed(b.y, 3) << ").\n";
  }
}

void write_header(std::ostream& md, const PlanResult& plan, const std::string& floorplan_file,
                  const std::string& tool_version) {
  const FloorPlan& fp = plan.floorplan;
  const auto& sys = fp.system;
  const auto& o = plan.options;
  const double sigma_mm = coverage::range_sigma_m(sys) * 1000.0;
  md << "# SAPPO deployment plan: " << md_text(fp.name) << "\n\n";
  md << "Made by sappo " << tool_version << " from `" << floorplan_file << "` (seed " << o.seed
     << "). Target: " << pct(o.target) << " of each room's navigable area "
     << (o.simplified ? "heard by two or more beacons" : "localizable") << ", at most " << o.max_per_room
     << " beacons per room, arcs";
  for (double a : o.arcs) md << " " << fixed(a, 0) << "°";
  md << ".\n\n";
  md << "Model: beacons at " << metres(sys.beacon_height_m) << ", robot emitters at " << metres(sys.emitter_height_m)
     << ", " << metres(sys.range_m) << " range (" << sys.transducer << "), robot radius " << metres(sys.robot_radius_m)
     << ". Localizable: "
     << "two or more beacons hear the robot, no mirror ambiguity, HDOP ≤ " << fixed(sys.hdop_max, 1)
     << " (expected error ≤ " << fixed(sys.hdop_max * sigma_mm, 1) << " mm with " << fixed(sys.sigma_tof_us, 0)
     << " µs of timing jitter).\n";
  const bool beam = coverage::hearing_model(sys) == coverage::HearingModel::beam;
  md << "\nHearing model: **" << geometry::to_string(sys.hearing_model) << "** "
     << (beam ? "(SPEC §14: a link margin from the transducers' piston directivity, spreading and air "
                "absorption; line of sight as in §3)"
              : "(SPEC §3: range, the beacon's arc and both ends' vertical cones; line of sight)")
     << ".\n";
  if (o.simplified) {
    md << "\n**The seed's simplified mode**: beacon and emitter at the same height (no blind "
          "zone), a robot of no size, and two-beacon coverage as the criterion, as in the "
          "thesis's own figures. Plan with the default model before mounting anything.\n";
  }
}

}  // namespace

ModelComparison compare_models(const PlanResult& a, const PlanResult& b) {
  const PlanResult* by_model[2] = {&a, &b};
  if (coverage::hearing_model(a.floorplan.system) == coverage::HearingModel::beam) std::swap(by_model[0], by_model[1]);
  ModelComparison c;
  coverage::CoverageReport judged[2][2];
  for (int made = 0; made < 2; ++made) {
    for (int judge = 0; judge < 2; ++judge) {
      FloorPlan fp = by_model[made]->floorplan;
      fp.system.hearing_model = geometry::kHearingModels[judge];
      coverage::CoverageOptions same_rooms;
      same_rooms.include_outdoor = by_model[made]->options.include_outdoor;
      judged[made][judge] = made == judge
                                ? by_model[made]->house
                                : coverage::evaluate(coverage::Scene(fp), by_model[made]->beacons, same_rooms);
      c.house_share[made][judge] = judged[made][judge].house.localizable_fraction;
    }
  }
  for (std::size_t r = 0; r < a.rooms.size(); ++r) {
    ModelComparison::Room room;
    room.id = a.rooms[r].id;
    for (int m = 0; m < 2; ++m) {
      room.beacons[m] = by_model[m]->rooms[r].beacons.size();
      room.target_met[m] = by_model[m]->rooms[r].target_met;
      for (int judge = 0; judge < 2; ++judge) room.share[m][judge] = judged[m][judge].rooms[r].localizable_fraction;
    }
    c.rooms.push_back(room);
  }
  return c;
}

PlanOutputs plan_outputs(const PlanResult& plan, const std::string& floorplan_file, const std::string& tool_version,
                         const PowerModel& power, const ModelComparison* comparison) {
  PlanOutputs out;
  const auto file = plan_file(plan, floorplan_file, tool_version);
  out.plan_json = geometry::plan_to_json(file);
  out.beacons_json = geometry::beacons_to_json(plan.beacons);

  const FloorPlan& fp = plan.floorplan;
  const auto& sys = fp.system;
  std::ostringstream md;
  write_header(md, plan, floorplan_file, tool_version);
  int mains_total = 0;
  for (const auto& b : plan.beacons) mains_total += b.power == geometry::Power::mains;
  md << "\n## Summary\n\n";
  md << plan.beacons.size() << " beacons (" << mains_total << " mains, "
     << plan.beacons.size() - static_cast<std::size_t>(mains_total) << " battery). With every beacon "
     << "working together, ";
  if (plan.house.left_out.empty()) {
    md << pct(plan.house.house.localizable_fraction) << " of the house's " << fixed(plan.house.house.navigable_m2, 1)
       << " m² of navigable floor is localizable.\n\n";
  } else {
    md << pct(plan.house.house.localizable_fraction) << " of the " << fixed(plan.house.house.navigable_m2, 1)
       << " m² of navigable floor in the rooms planned is localizable. Outdoor rooms left out (`sappo plan "
          "--include-outdoor` plans them):";
    for (const auto& id : plan.house.left_out) md << " " << md_text(id);
    md << "; with them the house's " << fixed(plan.house.every_room.navigable_m2, 1) << " m² are "
       << pct(plan.house.every_room.localizable_fraction) << " localizable.\n\n";
  }
  if (plan.house_plan.enabled) {
    detail::write_house_summary(md, plan);
  } else {
    write_room_summary(md, plan);
  }
  if (plan.house_plan.enabled) {
    detail::write_house_rooms(md, plan);
    detail::write_routes(md, plan);
    detail::write_serving(md, plan);
    detail::write_house_curve(md, plan);
  } else {
    write_rooms(md, plan);
    detail::write_neighbours_hint(md, plan);
    write_two_beacons(md, plan);
  }
  if (comparison) write_comparison(md, plan, *comparison);
  write_mounting_list(md, plan);
  if (!plan.doorways.empty()) {
    md << "\n## Crossing the doorways\n\n";
    md << "Along the line through each open doorway, from 0.6 m inside one room to 0.6 m "
          "inside the other, every beacon of the house working.\n\n";
    md << "| opening | between | localizable | beacons heard | worst HDOP |\n|---|---|---|---|---|\n";
    for (const auto& d : plan.doorways) {
      md << "| " << md_text(d.id) << " | " << room_name(fp, d.rooms[0]) << " – " << room_name(fp, d.rooms[1]) << " | "
         << pct(d.localizable_share) << " | " << d.min_heard << "–" << d.max_heard << " | "
         << (d.localizable_share > 0 ? fixed(d.worst_hdop, 2) : std::string("-")) << " |\n";
    }
  }

  md << "\n## Power\n\n";
  md << "A beacon within " << metres(sys.cable_reach_m)
     << " of an outlet is mains-powered; the "
        "others run on batteries (seed §10.4-10.5).\n\n";
  const bool any_battery = mains_total < static_cast<int>(plan.beacons.size());
  if (any_battery) {
    md << "| beacon | nearest outlet | life on standby | life with " << fixed(power.active_minutes_per_day, 0)
       << " min of use a day |\n|---|---|---|---|\n";
    for (const auto& b : plan.beacons) {
      if (b.power == geometry::Power::mains) continue;
      const double d = nearest_outlet(fp, b.position());
      md << "| " << md_text(b.id) << " | " << (std::isfinite(d) ? metres(d) : std::string("none")) << " | "
         << fixed(power.life_days(b.transducer_count(), 0.0), 0) << " days | "
         << fixed(power.life_days(b.transducer_count(), power.active_minutes_per_day), 0) << " days |\n";
    }
    md << "\nAssumptions: a " << fixed(power.battery_mAh, 0) << " mAh pack; the ATmega328 "
       << "sleeps in power-down at " << fixed(power.power_down_mA, 2) << " mA and wakes every "
       << fixed(power.wake_period_s, 0) << " s to listen " << fixed(power.listen_s * 1000, 0)
       << " ms (seed §10.4.1, §10.5) at " << fixed(power.mcu_awake_mA, 1) << " mA (seed Table 1, "
       << "idle at 16 MHz) plus " << fixed(power.radio_rx_mA, 1) << " mA for the nRF24L01 "
       << "receiving (datasheet): " << fixed(power.standby_mA(), 2) << " mA on average. While "
       << "a robot is in reach the beacon stays awake with its receivers powered (" << fixed(power.receiver_mA, 1)
       << " mA each, datasheet). The seed reports more than "
       << "four months on five AA cells in standby.\n";
  } else {
    md << "Every beacon is mains-powered.\n";
  }

  md << "\n## Update rate\n\n";
  md << "The seed's two cycle algorithms (§11.1): waiting for the echo to die out (" << fixed(sys.min_cycle_ms, 0)
     << " ms a cycle), or ending the cycle when the last "
        "hearing beacon has confirmed (the longest flight plus one "
     << fixed(kReplySlot_ms, 1) << " ms radio reply per beacon, our assumption).\n\n";
  md << "| room | echo wait | confirmation, typical | confirmation, slowest spot |\n|---|---|---|---|\n";
  const auto rates = update_rates(plan);
  for (std::size_t r = 0; r < rates.size(); ++r) {
    md << "| " << md_text(fp.rooms[r].name) << " | " << fixed(rates[r].echo_wait_hz, 0) << " Hz | "
       << (rates[r].confirm_typical_hz > 0 ? fixed(rates[r].confirm_typical_hz, 0) + " Hz" : "-") << " | "
       << (rates[r].confirm_worst_hz > 0 ? fixed(rates[r].confirm_worst_hz, 0) + " Hz" : "-") << " |\n";
  }

  detail::write_bill_of_materials(md, plan, mains_total);
  out.report_md = md.str();
  return out;
}

}  // namespace sappo::planner
