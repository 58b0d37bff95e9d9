// What the readers and writers of our file formats share (internal header): the format
// check, the `system` parameter names, and the way a reader becomes a Result.
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "json_reader.hpp"
#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::geometry::detail {

// A beacon or opening endpoint counts as on a wall within this distance (SPEC §5: 1 cm).
inline constexpr double kOnWall_m = 0.01;

// The `format` and `version` every document starts with.
void check_format(const Node& root, std::string_view format);

// A number that must be greater than 0.
double positive(const Node& node);

// The numeric `system` parameters by their file names (SPEC §2), for reading and writing.
struct SystemNumber {
  const char* name;
  double SystemParams::*member;
};
inline constexpr SystemNumber kSystemNumbers[] = {
    {"beacon_height_m", &SystemParams::beacon_height_m},
    {"emitter_height_m", &SystemParams::emitter_height_m},
    {"arc_deg", &SystemParams::arc_deg},
    {"cone_deg", &SystemParams::cone_deg},
    {"tilt_deg", &SystemParams::tilt_deg},
    {"emitter_cone_deg", &SystemParams::emitter_cone_deg},
    {"emitter_tilt_deg", &SystemParams::emitter_tilt_deg},
    {"range_m", &SystemParams::range_m},
    {"ring_side_m", &SystemParams::ring_side_m},
    {"ring_gap_m", &SystemParams::ring_gap_m},
    {"beacon_side_m", &SystemParams::beacon_side_m},
    {"latency_us", &SystemParams::latency_us},
    {"sigma_tof_us", &SystemParams::sigma_tof_us},
    {"outlier_share", &SystemParams::outlier_share},
    {"temperature_c", &SystemParams::temperature_c},
    {"min_cycle_ms", &SystemParams::min_cycle_ms},
    {"robot_radius_m", &SystemParams::robot_radius_m},
    {"ceiling_height_m", &SystemParams::ceiling_height_m},
    {"hdop_max", &SystemParams::hdop_max},
    {"target_fraction", &SystemParams::target_fraction},
    {"cable_reach_m", &SystemParams::cable_reach_m},
    {"route_half_width_m", &SystemParams::route_half_width_m},
    {"beam_frequency_hz", &SystemParams::beam_frequency_hz},
    {"beam_piston_radius_m", &SystemParams::beam_piston_radius_m},
    {"beam_floor_db", &SystemParams::beam_floor_db},
};

// Every item of `array` has an id of its own.
template <class T, class F>
void check_unique_ids(const Node& array, const std::vector<T>& items, F id_of, const char* what) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!seen.insert(id_of(items[i])).second) {
      array[i].at("id").fail(std::string("duplicate ") + what + " id '" + id_of(items[i]) + "'");
    }
  }
}

// The floor plan and beacon readers, which a plan file reuses for what it embeds.
FloorPlan read_floorplan(const Node& root);
std::vector<Beacon> read_beacon_array(const Node& array, const FloorPlan& plan);

// Parses `text` and runs `reader` on its root; an InputError becomes the Result's Diagnostic.
template <class T, class Reader>
Result<T> run_loader(std::string_view text, const std::string& source, Reader reader) {
  Result<T> out;
  try {
    const nlohmann::json doc = parse_json_strict(text);
    Node root(doc, "", &out.warnings, &source);
    out.value = reader(root);
  } catch (const InputError& e) {
    out.error = Diagnostic{source, e.path.empty() ? "(document)" : e.path, e.message};
    out.value.reset();
  }
  return out;
}

// Reads the file at `path` and parses its text with `parse(text, path)`.
template <class T, class Parse>
Result<T> load_file(const std::string& path, Parse parse) {
  auto text = read_input_file(path, limits::kMaxJsonFileBytes);
  if (!text.ok()) return Result<T>::failure(*text.error);
  return parse(*text.value, path);
}

}  // namespace sappo::geometry::detail
