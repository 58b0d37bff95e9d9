#include "sappo/planner/report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sappo/planner/candidates.hpp"

namespace sappo::planner {
namespace {

using ordered_json = nlohmann::ordered_json;

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
std::string pct(double f) { return fmt("%.1f", f * 100.0) + " %"; }
std::string metres(double v) { return fmt("%.2f", v) + " m"; }

double rounded(double v, double unit) {
  const double scale = std::round(1.0 / unit);
  return std::round(v * scale) / scale;
}

std::string room_name(const FloorPlan& plan, const std::string& id) {
  const int i = plan.room_index(id);
  return i >= 0 ? plan.rooms[static_cast<std::size_t>(i)].name : id;
}

double nearest_outlet(const FloorPlan& plan, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : plan.outlets) best = std::min(best, geometry::distance(o, p));
  return best;
}

// Unit costs. The seed prices the receivers and the radio (§9.1-9.2); the rest are our
// assumptions for common modules in 2025, marked as such in the report.
struct Part {
  const char* name;
  double unit_eur;
  bool from_seed;
};
constexpr Part kReceiver{"HC-SR04 module, emitter removed (receiver)", 1.00, true};
constexpr Part kEmitter{"HC-SR04 module (robot ring emitter)", 1.00, true};
constexpr Part kLongRange{"SRF02 transducer", 30.00, true};
constexpr Part kRadio{"nRF24L01 radio", 0.60, true};
constexpr Part kSync{"433 MHz receiver (sync)", 0.50, false};
constexpr Part kSyncTx{"433 MHz transmitter (sync)", 0.50, false};
constexpr Part kMcu{"ATmega328P with 16 MHz crystal", 2.50, false};
constexpr Part kMains{"230 V to 5 V module and 3.3 V regulator", 2.50, false};
constexpr Part kBattery{"two battery packs (5 V and 3.3 V) with holders", 4.00, false};
constexpr Part kBoard{"PCB and enclosure", 2.00, false};

}  // namespace

double PowerModel::standby_mA() const {
  return power_down_mA + (mcu_awake_mA + radio_rx_mA) * listen_s / wake_period_s;
}

double PowerModel::active_mA(int transducers) const {
  return mcu_awake_mA + radio_rx_mA + receiver_mA * transducers;
}

double PowerModel::life_days(int transducers, double minutes_per_day) const {
  const double active_h = minutes_per_day / 60.0;
  const double per_day = standby_mA() * (24.0 - active_h) + active_mA(transducers) * active_h;
  return battery_mAh / per_day;
}

bool PowerModel::IsValid(geometry::FieldError* error) const {
  if (!(battery_mAh > 0 && battery_mAh < 1e6)) {
    if (error) *error = geometry::FieldError{"battery_mAh", "must be positive"};
    return false;
  }
  if (!(active_minutes_per_day >= 0 && active_minutes_per_day <= 1440)) {
    if (error) *error = geometry::FieldError{"active_minutes_per_day", "must be in [0, 1440]"};
    return false;
  }
  return true;
}

std::vector<UpdateRate> update_rates(const PlanResult& plan) {
  const auto& g = plan.grid;
  const auto& sys = plan.floorplan.system;
  const double c = coverage::speed_of_sound(sys.temperature_c);
  std::vector<coverage::CellMask> masks;
  for (const auto& r : plan.exact.beacon_regions) masks.push_back(coverage::rasterize(r, g.grid));
  std::vector<std::vector<double>> cycles(plan.floorplan.rooms.size());
  for (int j = 0; j < g.grid.ny; ++j) {
    for (int i = 0; i < g.grid.nx; ++i) {
      const std::size_t cell = g.grid.index(i, j);
      if (g.room[cell] < 0 || !g.navigable[cell] || !g.localizable[cell]) continue;
      const Vec2 p = g.grid.centre(i, j);
      double farthest = 0.0;
      int heard = 0;
      for (std::size_t b = 0; b < masks.size(); ++b) {
        if (!masks[b].test(cell)) continue;
        const auto& bc = plan.beacons[b];
        const double dz = bc.z - sys.emitter_height_m;
        farthest = std::max(farthest, std::hypot(geometry::distance(p, bc.position()), dz));
        ++heard;
      }
      cycles[static_cast<std::size_t>(g.room[cell])].push_back(farthest / c + heard * kReplySlot_ms * 1e-3);
    }
  }
  std::vector<UpdateRate> out(cycles.size());
  for (std::size_t r = 0; r < cycles.size(); ++r) {
    out[r].echo_wait_hz = 1000.0 / sys.min_cycle_ms;
    if (cycles[r].empty()) continue;
    out[r].confirm_worst_hz = 1.0 / *std::max_element(cycles[r].begin(), cycles[r].end());
    out[r].confirm_typical_hz = 1.0 / coverage::percentile(cycles[r], 50.0);
  }
  return out;
}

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
    j["localizable_fraction"] = rounded(rp.fraction, 1e-6);
    j["localizable_fraction_house"] = rounded(plan.house.rooms[r].localizable_fraction, 1e-6);
    j["best_with_one_fewer"] = rounded(rp.best_with_one_fewer, 1e-6);
    ordered_json by_count = ordered_json::array();
    for (double f : rp.best_by_count) by_count.push_back(rounded(f, 1e-6));
    j["best_by_count"] = by_count;
    j["p95_hdop"] = rounded(rp.p95_hdop, 1e-4);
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
    j["localizable_share"] = rounded(d.localizable_share, 1e-6);
    j["beacons_heard"] = {d.min_heard, d.max_heard};
    j["worst_hdop"] = rounded(d.worst_hdop, 1e-4);
    doors.push_back(std::move(j));
  }
  file.doorways_json = doors.dump();
  return file;
}

PlanOutputs plan_outputs(const PlanResult& plan, const std::string& floorplan_file,
                         const std::string& tool_version, const PowerModel& power) {
  PlanOutputs out;
  const auto file = plan_file(plan, floorplan_file, tool_version);
  out.plan_json = geometry::plan_to_json(file);
  out.beacons_json = geometry::beacons_to_json(plan.beacons);

  const FloorPlan& fp = plan.floorplan;
  const auto& sys = fp.system;
  const auto& o = plan.options;
  const double sigma_mm = coverage::range_sigma_m(sys) * 1000.0;
  std::ostringstream md;
  md << "# SAPPO deployment plan: " << fp.name << "\n\n";
  md << "Made by sappo " << tool_version << " from `" << floorplan_file << "` (seed " << o.seed
     << "). Target: " << pct(o.target) << " of each room's navigable area "
     << (o.simplified ? "heard by two or more beacons" : "localizable") << ", at most "
     << o.max_per_room << " beacons per room, arcs";
  for (double a : o.arcs) md << " " << fmt("%.0f", a) << "°";
  md << ".\n\n";
  md << "Model: beacons at " << metres(sys.beacon_height_m) << ", robot emitters at "
     << metres(sys.emitter_height_m) << ", " << metres(sys.range_m) << " range ("
     << sys.transducer << "), robot radius " << metres(sys.robot_radius_m) << ". Localizable: "
     << "two or more beacons hear the robot, no mirror ambiguity, HDOP ≤ " << fmt("%.1f", sys.hdop_max)
     << " (expected error ≤ " << fmt("%.1f", sys.hdop_max * sigma_mm) << " mm with "
     << fmt("%.0f", sys.sigma_tof_us) << " µs of timing jitter).\n";
  if (o.simplified) {
    md << "\n**The seed's simplified mode**: beacon and emitter at the same height (no blind "
          "zone), a robot of no size, and two-beacon coverage as the criterion, as in the "
          "thesis's own figures. Plan with the default model before mounting anything.\n";
  }
  int mains_total = 0;
  for (const auto& b : plan.beacons) mains_total += b.power == geometry::Power::mains;
  md << "\n## Summary\n\n";
  md << plan.beacons.size() << " beacons (" << mains_total << " mains, "
     << plan.beacons.size() - static_cast<std::size_t>(mains_total) << " battery). With every beacon "
     << "working together, " << pct(plan.house.house.localizable_fraction) << " of the house's "
     << fmt("%.1f", plan.house.house.navigable_m2) << " m² of navigable floor is localizable.\n\n";
  std::vector<std::string> missed;
  for (const auto& rp : plan.rooms) {
    if (!rp.target_met) missed.push_back(rp.id);
  }
  if (missed.empty()) {
    md << "Every room reaches the target with its own beacons.\n";
  } else {
    md << "**Rooms that do not reach the target** with up to " << o.max_per_room
       << " beacons of their own:";
    for (const auto& id : missed) md << " " << id;
    md << ". Their best layout is listed; see the table for how far it gets.\n";
  }

  md << "\n## Rooms\n\n";
  md << "`own`: the room's beacons alone (what the planner optimised); `house`: with the "
        "neighbours' beacons heard through open doors.\n\n";
  md << "| room | beacons | localizable (own) | localizable (house) | p95 error | best with one fewer |\n";
  md << "|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const RoomPlan& rp = plan.rooms[r];
    const auto& hr = plan.house.rooms[r];
    const std::string err = hr.expected_error_m.valid ? fmt("%.1f", hr.expected_error_m.p95 * 1000.0) + " mm" : "-";
    md << "| " << fp.rooms[r].name << " (" << rp.id << ") | " << rp.beacons.size()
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
    md << ": the " << fmt("%.2f", blind) << " m blind zone under each beacon, the robot's size, "
       << "mirror ambiguity and HDOP all take their share.\n\n";
  }
  md << "| room | best share with 2 beacons | beacons planned |\n|---|---|---|\n";
  std::size_t two_enough = 0;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    const RoomPlan& rp = plan.rooms[r];
    const double two = rp.best_by_count.size() >= 2 ? rp.best_by_count[1] : 0.0;
    if (rp.target_met && rp.beacons.size() <= 2) ++two_enough;
    md << "| " << fp.rooms[r].name << " | " << (rp.best_by_count.size() >= 2 ? pct(two) : std::string("-"))
       << " | " << rp.beacons.size() << " |\n";
  }
  md << "\n" << two_enough << " of " << plan.rooms.size() << " rooms reach the target with two beacons.\n";

  md << "\n## Mounting list\n\n";
  md << "Heights are from the floor to the receivers. Facing is the middle of the arc, in "
        "degrees counter-clockwise from east (x), with the compass point.\n\n";
  for (const auto& b : plan.beacons) {
    const auto room = static_cast<std::size_t>(fp.room_index(b.room));
    md << "- **" << b.id << "**, " << fp.rooms[room].name << ", "
       << describe_wall_position(fp, room, b.position()) << ", " << metres(b.z) << " high, facing "
       << fmt("%.1f", b.yaw_deg) << "° (" << compass_point(b.yaw_deg) << "), "
       << fmt("%.0f", b.arc_deg) << "° arc, " << (b.power == geometry::Power::mains ? "mains" : "battery")
       << ". At (" << fmt("%.3f", b.x) << ", " << fmt("%.3f", b.y) << ").\n";
  }

  if (!plan.doorways.empty()) {
    md << "\n## Crossing the doorways\n\n";
    md << "Along the line through each open doorway, from 0.6 m inside one room to 0.6 m "
          "inside the other, every beacon of the house working.\n\n";
    md << "| opening | between | localizable | beacons heard | worst HDOP |\n|---|---|---|---|---|\n";
    for (const auto& d : plan.doorways) {
      md << "| " << d.id << " | " << room_name(fp, d.rooms[0]) << " – " << room_name(fp, d.rooms[1])
         << " | " << pct(d.localizable_share) << " | " << d.min_heard << "–" << d.max_heard << " | "
         << (d.localizable_share > 0 ? fmt("%.2f", d.worst_hdop) : std::string("-")) << " |\n";
    }
  }

  md << "\n## Power\n\n";
  md << "A beacon within " << metres(sys.cable_reach_m) << " of an outlet is mains-powered; the "
        "others run on batteries (seed §10.4-10.5).\n\n";
  const bool any_battery = mains_total < static_cast<int>(plan.beacons.size());
  if (any_battery) {
    md << "| beacon | nearest outlet | life on standby | life with " << fmt("%.0f", power.active_minutes_per_day)
       << " min of use a day |\n|---|---|---|---|\n";
    for (const auto& b : plan.beacons) {
      if (b.power == geometry::Power::mains) continue;
      const double d = nearest_outlet(fp, b.position());
      md << "| " << b.id << " | " << (std::isfinite(d) ? metres(d) : std::string("none")) << " | "
         << fmt("%.0f", power.life_days(b.transducer_count(), 0.0)) << " days | "
         << fmt("%.0f", power.life_days(b.transducer_count(), power.active_minutes_per_day)) << " days |\n";
    }
    md << "\nAssumptions: a " << fmt("%.0f", power.battery_mAh) << " mAh pack; the ATmega328 "
       << "sleeps in power-down at " << fmt("%.2f", power.power_down_mA) << " mA and wakes every "
       << fmt("%.0f", power.wake_period_s) << " s to listen " << fmt("%.0f", power.listen_s * 1000)
       << " ms (seed §10.4.1, §10.5) at " << fmt("%.1f", power.mcu_awake_mA) << " mA (seed Table 1, "
       << "idle at 16 MHz) plus " << fmt("%.1f", power.radio_rx_mA) << " mA for the nRF24L01 "
       << "receiving (datasheet): " << fmt("%.2f", power.standby_mA()) << " mA on average. While "
       << "a robot is in reach the beacon stays awake with its receivers powered ("
       << fmt("%.1f", power.receiver_mA) << " mA each, datasheet). The seed reports more than "
       << "four months on five AA cells in standby.\n";
  } else {
    md << "Every beacon is mains-powered.\n";
  }

  md << "\n## Update rate\n\n";
  md << "The seed's two cycle algorithms (§11.1): waiting for the echo to die out ("
     << fmt("%.0f", sys.min_cycle_ms) << " ms a cycle), or ending the cycle when the last "
        "hearing beacon has confirmed (the longest flight plus one "
     << fmt("%.1f", kReplySlot_ms) << " ms radio reply per beacon, our assumption).\n\n";
  md << "| room | echo wait | confirmation, typical | confirmation, slowest spot |\n|---|---|---|---|\n";
  const auto rates = update_rates(plan);
  for (std::size_t r = 0; r < rates.size(); ++r) {
    md << "| " << fp.rooms[r].name << " | " << fmt("%.0f", rates[r].echo_wait_hz) << " Hz | "
       << (rates[r].confirm_typical_hz > 0 ? fmt("%.0f", rates[r].confirm_typical_hz) + " Hz" : "-") << " | "
       << (rates[r].confirm_worst_hz > 0 ? fmt("%.0f", rates[r].confirm_worst_hz) + " Hz" : "-") << " |\n";
  }

  md << "\n## Bill of materials\n\n";
  int transducers = 0, long_range = 0;
  for (const auto& b : plan.beacons) {
    (b.transducer == "hc-sr04" ? transducers : long_range) += b.transducer_count();
  }
  const int n = static_cast<int>(plan.beacons.size());
  const int battery = n - mains_total;
  struct Line {
    Part part;
    int count;
  };
  std::vector<Line> lines = {{kReceiver, transducers}, {kLongRange, long_range}, {kRadio, n},
                             {kSync, n},               {kMcu, n},               {kMains, mains_total},
                             {kBattery, battery},      {kBoard, n}};
  const int ring = std::max(sys.ring_sides, 1);
  std::vector<Line> robot = {{kEmitter, ring}, {kRadio, 1}, {kSyncTx, 1}};
  md << "| item | count | unit | total | price from |\n|---|---|---|---|---|\n";
  double total = 0.0;
  auto line = [&](const Line& l, const char* prefix) {
    if (l.count == 0) return;
    const double t = l.part.unit_eur * l.count;
    total += t;
    md << "| " << prefix << l.part.name << " | " << l.count << " | " << fmt("%.2f", l.part.unit_eur)
       << " € | " << fmt("%.2f", t) << " € | " << (l.part.from_seed ? "seed §9" : "our estimate") << " |\n";
  };
  for (const auto& l : lines) line(l, "beacons: ");
  for (const auto& l : robot) line(l, "robot: ");
  md << "| **total** | | | **" << fmt("%.2f", total) << " €** | |\n";
  md << "\nThe robot's own microcontroller is not counted.\n";
  out.report_md = md.str();
  return out;
}

}  // namespace sappo::planner
