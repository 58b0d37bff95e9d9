// The fuzz harnesses: what each reader must do with any bytes at all, and what a small house's
// coverage must satisfy whatever its shape. See harnesses.hpp.
#include "harnesses.hpp"

#include "house_from_bytes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sappo/coverage/coverage.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/sweethome/home.hpp"
#include "sappo/verification/logs.hpp"

#ifndef SAPPO_FUZZ_DATA_DIR
#error "SAPPO_FUZZ_DATA_DIR must name the folder of the examples and seeds"
#endif

namespace sappo::fuzz {
namespace {

std::string read_data(const std::string& relative) {
  const std::string path = std::string(SAPPO_FUZZ_DATA_DIR) + "/" + relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The floor plan the beacon files are read against, and the plan the logs are read against
// (its beacons B1-B4 are the ones the log seeds name).
const geometry::FloorPlan& house() {
  static const geometry::FloorPlan plan = [] {
    auto r = geometry::parse_floorplan(read_data("examples/house.json"), "house.json");
    if (!r.ok()) throw std::runtime_error("examples/house.json: " + r.error->str());
    return *r.value;
  }();
  return plan;
}
const geometry::PlanFile& seed_plan() {
  static const geometry::PlanFile plan = [] {
    auto r = geometry::parse_plan(read_data("fuzz/seeds/plan/seed_room_plan.json"), "plan.json");
    if (!r.ok()) throw std::runtime_error("fuzz/seeds/plan/seed_room_plan.json: " + r.error->str());
    return *r.value;
  }();
  return plan;
}

// A refusal must be one Diagnostic naming the file, a place and a rule; an acceptance carries
// no error.
template <class T>
std::string check_outcome(const geometry::Result<T>& r, const std::string& source) {
  if (r.ok()) return r.error ? "a value and an error at once: " + r.error->str() : "";
  if (!r.error) return "neither a value nor an error";
  if (r.error->file != source)
    return "the error names \"" + r.error->file + "\", not \"" + source + "\": " + r.error->str();
  if (r.error->path.empty()) return "the error names no place: " + r.error->str();
  if (r.error->message.empty()) return "the error states no rule: " + r.error->str();
  return "";
}

// What a reader accepted, written out and read again, must be accepted and written the same:
// the tool's own files are inputs too (plan.json feeds every later command).
template <class Parse, class Write>
std::string check_round_trip(const std::string& written, Parse parse, Write write) {
  auto again = parse(written);
  if (!again.ok()) return "its own writing is refused: " + again.error->str();
  if (write(*again.value) != written) return "writing what was read, then reading and writing it again, changes it";
  return "";
}

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }

// What the CLI prints to stderr after an import: printable lines (a name from the home shown
// with its control characters escaped), none of them unbounded.
std::string check_summary_text(const std::string& text) {
  std::size_t line = 0;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      line = 0;
      continue;
    }
    if (u < 0x20 || u == 0x7f) return "the import summary holds the control byte " + std::to_string(u);
    if (++line > 2000) return "the import summary has a line longer than 2000 bytes";
  }
  return "";
}

std::vector<std::string> room_ids(const geometry::FloorPlan& plan) {
  std::vector<std::string> ids;
  for (const auto& r : plan.rooms) ids.push_back(r.id);
  return ids;
}

}  // namespace

std::string check_floorplan(std::string_view bytes) {
  auto parse = [](std::string_view t) { return geometry::parse_floorplan(t, "fuzz.json"); };
  const auto r = parse(bytes);
  if (auto fault = check_outcome(r, "fuzz.json"); !fault.empty() || !r.ok()) return fault;
  return check_round_trip(geometry::floorplan_to_json(*r.value), parse, geometry::floorplan_to_json);
}

std::string check_beacons(std::string_view bytes) {
  auto parse = [](std::string_view t) { return geometry::parse_beacons(t, "fuzz.beacons.json", house()); };
  const auto r = parse(bytes);
  if (auto fault = check_outcome(r, "fuzz.beacons.json"); !fault.empty() || !r.ok()) return fault;
  return check_round_trip(geometry::beacons_to_json(*r.value), parse, geometry::beacons_to_json);
}

std::string check_plan(std::string_view bytes) {
  auto parse = [](std::string_view t) { return geometry::parse_plan(t, "fuzz.plan.json"); };
  const auto r = parse(bytes);
  if (auto fault = check_outcome(r, "fuzz.plan.json"); !fault.empty() || !r.ok()) return fault;
  return check_round_trip(geometry::plan_to_json(*r.value), parse, geometry::plan_to_json);
}

std::string check_log(std::string_view bytes) {
  const geometry::PlanFile& plan = seed_plan();
  auto parse = [&plan](std::string_view t) { return verification::parse_log(t, "fuzz.csv", plan); };
  const auto r = parse(bytes);
  if (auto fault = check_outcome(r, "fuzz.csv"); !fault.empty() || !r.ok()) return fault;
  for (const auto& row : *r.value) {
    if (row.beacon < 0 || static_cast<std::size_t>(row.beacon) >= plan.beacons.size())
      return "a row names no beacon of the plan";
    if (!std::isfinite(row.t_s) || !std::isfinite(row.tof_us) || !std::isfinite(row.temperature_c))
      return "a non-finite value was accepted";
  }
  auto write = [&plan](const std::vector<verification::LogRow>& rows) { return verification::log_to_csv(rows, plan); };
  return check_round_trip(write(*r.value), parse, write);
}

std::string check_path(std::string_view bytes) {
  auto parse = [](std::string_view t) { return verification::parse_path(t, "fuzz.csv"); };
  const auto r = parse(bytes);
  if (auto fault = check_outcome(r, "fuzz.csv"); !fault.empty() || !r.ok()) return fault;
  const auto& path = *r.value;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto& p = path[i];
    if (!std::isfinite(p.t_s) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading_deg))
      return "a non-finite value was accepted";
    if (i > 0 && !(p.t_s > path[i - 1].t_s)) return "time does not increase, yet the path was accepted";
  }
  // Between and beyond its rows the path must stay finite and within its rows' box, up to the
  // rounding of a + f·(b − a) (found by the fuzzer: 1e-13 m past a row 530 m away).
  if (!path.empty()) {
    double lo_x = path[0].x, hi_x = lo_x, lo_y = path[0].y, hi_y = lo_y;
    for (const auto& p : path)
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
    const double slack = 1e-12 * (1.0 + std::max({std::abs(lo_x), std::abs(hi_x), std::abs(lo_y), std::abs(hi_y)}));
    const double t0 = path.front().t_s, t1 = path.back().t_s;
    for (int k = -1; k <= 17; ++k) {
      const auto at = verification::path_at(path, t0 + (t1 - t0) * k / 16.0);
      if (!std::isfinite(at.heading_deg) ||
          !(at.x >= lo_x - slack && at.x <= hi_x + slack && at.y >= lo_y - slack && at.y <= hi_y + slack)) {
        return "path_at leaves the path's rows";
      }
    }
  }
  return check_round_trip(verification::path_to_csv(path), parse, verification::path_to_csv);
}

std::string check_coverage(std::string_view bytes) {
  // The house is drawn from the bytes (house_from_bytes below), then read back through the
  // floor plan and beacon readers, which refuse what is not a legal house: what reaches the
  // evaluation is a house a user could have written.
  const auto drawn = house_from_bytes(bytes);
  const auto floorplan = geometry::parse_floorplan(geometry::floorplan_to_json(drawn.floorplan), "fuzz.json");
  if (auto fault = check_outcome(floorplan, "fuzz.json"); !fault.empty() || !floorplan.ok()) return fault;
  const auto beacons =
      geometry::parse_beacons(geometry::beacons_to_json(drawn.beacons), "fuzz.beacons.json", *floorplan.value);
  if (auto fault = check_outcome(beacons, "fuzz.beacons.json"); !fault.empty() || !beacons.ok()) return fault;
  const double cell_m = 0.25;
  if (coverage::check_grid_cells(*floorplan.value, cell_m, 4000)) return "";
  const coverage::Scene scene(*floorplan.value);
  coverage::CoverageOptions options;
  options.cell_m = cell_m;
  const auto report = coverage::evaluate(scene, *beacons.value, options);
  if (report.rooms.size() != floorplan.value->rooms.size()) return "the report has not one entry per room";
  // Each figure must lie within the one that bounds it, up to the exact regions' chords.
  for (const auto& room : report.rooms) {
    const double slack = 1e-6 * std::max(1.0, room.area_m2);
    const double values[] = {room.area_m2,       room.navigable_m2, room.covered_m2[0], room.covered_m2[1],
                             room.covered_m2[2], room.ambiguous_m2, room.localizable_m2};
    for (double v : values)
      if (!finite_nonnegative(v)) return "room " + room.id + ": a negative or non-finite area";
    if (room.navigable_m2 > room.area_m2 + slack) return "room " + room.id + ": more navigable floor than floor";
    if (room.covered_m2[0] > room.navigable_m2 + slack) return "room " + room.id + ": more floor heard than navigable";
    if (room.covered_m2[1] > room.covered_m2[0] + slack || room.covered_m2[2] > room.covered_m2[1] + slack)
      return "room " + room.id + ": heard by 2 or 3 exceeds heard by 1 or 2";
    if (!(room.localizable_fraction >= 0.0 && room.localizable_fraction <= 1.0))
      return "room " + room.id + ": a localizable share outside [0, 1]";
    if (room.hdop.valid && !(room.hdop.p50 > 0.0 && room.hdop.p50 <= room.hdop.p95 && room.hdop.p95 <= room.hdop.max))
      return "room " + room.id + ": HDOP percentiles out of order or not positive";
  }
  if (!(report.house.localizable_fraction >= 0.0 && report.house.localizable_fraction <= 1.0))
    return "the house's localizable share lies outside [0, 1]";
  return "";
}

std::string check_home(std::string_view bytes) {
  const std::string source = "fuzz.sh3d";
  const auto r = sweethome::import_home_bytes(bytes, source, {});
  if (auto fault = check_outcome(r, source); !fault.empty() || !r.ok()) return fault;
  const sweethome::ImportedHome& home = *r.value;
  // The imported floor plan is what its JSON gives, and round-trips as a floor plan file does.
  auto parse = [&source](std::string_view t) { return geometry::parse_floorplan(t, source); };
  const std::string json = geometry::floorplan_to_json(home.plan);
  if (auto fault = check_round_trip(json, parse, geometry::floorplan_to_json); !fault.empty())
    return "the imported floor plan: " + fault;
  if (auto fault = check_summary_text(home.summary.text()); !fault.empty()) return fault;
  // The beacons found in the home go through the beacon reader as the CLI passes them: a beacon
  // the user moved out of every room is a refusal, which must be a legal one.
  const auto beacons = geometry::parse_beacons(geometry::beacons_to_json(home.beacons), source, home.plan);
  if (auto fault = check_outcome(beacons, source); !fault.empty()) return "the imported beacons: " + fault;
  if (home.plan.rooms.empty()) return "";

  // A home we read, we can write: its plan (with the beacons that parsed) goes back into it,
  // and the written home reads back with the same rooms and those beacons. Only an entry the
  // import never opens may still stop it: a damaged stored model, which the copy must check
  // (docs/spec.md §13), refused naming the entry.
  geometry::PlanFile plan;
  plan.floorplan = home.plan;
  if (beacons.ok()) plan.beacons = *beacons.value;
  const auto exported = sweethome::export_home_bytes(bytes, source, plan, {});
  if (auto fault = check_outcome(exported, source); !fault.empty()) return "the export: " + fault;
  if (!exported.ok()) {
    const bool damaged_entry = exported.error->path.rfind("zip entry '", 0) == 0 &&
                               exported.error->path != "zip entry 'Home.xml'" &&
                               exported.error->message.rfind("corrupt zip archive (", 0) == 0;
    if (damaged_entry) return "";
    return "a home that was read cannot be written back with its own plan: " + exported.error->str();
  }
  const auto again = sweethome::import_home_bytes(*exported.value, source, {});
  if (auto fault = check_outcome(again, source); !fault.empty()) return "the exported home: " + fault;
  if (!again.ok()) return "the exported home is refused: " + again.error->str();
  if (room_ids(again.value->plan) != room_ids(home.plan))
    return "the exported home has other rooms than the home it was made from";
  if (again.value->beacons.size() != plan.beacons.size()) {
    return "the exported home has " + std::to_string(again.value->beacons.size()) + " beacons, the plan " +
           std::to_string(plan.beacons.size());
  }
  return "";
}

Harness harness(std::string_view name) {
  if (name == "floorplan") return check_floorplan;
  if (name == "beacons") return check_beacons;
  if (name == "plan") return check_plan;
  if (name == "log") return check_log;
  if (name == "path") return check_path;
  if (name == "coverage") return check_coverage;
  if (name == "home") return check_home;
  return nullptr;
}

}  // namespace sappo::fuzz
