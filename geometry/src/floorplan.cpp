#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/text.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace sappo::geometry {

std::string_view to_string(HearingModel model) { return model == HearingModel::beam ? "beam" : "sector"; }

std::optional<HearingModel> hearing_model_named(std::string_view name) {
  for (const HearingModel m : kHearingModels) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}
namespace {

bool fail(FieldError* error, const std::string& field, const std::string& rule) {
  if (error) *error = {field, rule};
  return false;
}

std::string fmt(double v) { return general(v); }

}  // namespace

bool SystemParams::IsValid(geometry::FieldError* error) const {
  struct Rule {
    const char* name;
    double value;
    double lo;
    double hi;
    bool lo_open;
  };
  const Rule rules[] = {
      {"beacon_height_m", beacon_height_m, 0.0, 10.0, true},
      {"emitter_height_m", emitter_height_m, 0.0, 10.0, false},
      {"arc_deg", arc_deg, 0.0, 360.0, true},
      {"cone_deg", cone_deg, 0.0, 180.0, true},
      {"tilt_deg", tilt_deg, -90.0, 90.0, false},
      {"emitter_cone_deg", emitter_cone_deg, 0.0, 180.0, true},
      {"emitter_tilt_deg", emitter_tilt_deg, -90.0, 90.0, false},
      {"range_m", range_m, 0.0, 100.0, true},
      {"ring_side_m", ring_side_m, 0.0, 1.0, false},
      {"ring_gap_m", ring_gap_m, 0.0, 1.0, false},
      {"beacon_side_m", beacon_side_m, 0.0, 1.0, false},
      {"latency_us", latency_us, -1e5, 1e5, false},
      {"sigma_tof_us", sigma_tof_us, 0.0, 1e4, false},
      {"outlier_share", outlier_share, 0.0, 1.0, false},
      {"temperature_c", temperature_c, -40.0, 60.0, false},
      {"min_cycle_ms", min_cycle_ms, 0.0, 1e4, true},
      {"robot_radius_m", robot_radius_m, 0.0, 5.0, false},
      {"ceiling_height_m", ceiling_height_m, 0.0, 20.0, true},
      {"hdop_max", hdop_max, 0.0, 1e6, true},
      {"target_fraction", target_fraction, 0.0, 1.0, true},
      {"cable_reach_m", cable_reach_m, 0.0, 1e3, false},
      {"route_half_width_m", route_half_width_m, 0.0, 5.0, true},
      // Ultrasonic carriers; pistons from a pinhead to a 20 cm horn; a floor between "no side
      // lobes at all" (−200 dB) and "as loud off axis as on it" (0 dB).
      {"beam_frequency_hz", beam_frequency_hz, 1000.0, 500000.0, false},
      {"beam_piston_radius_m", beam_piston_radius_m, 0.0, 0.1, true},
      {"beam_floor_db", beam_floor_db, -200.0, 0.0, false},
  };
  for (const auto& r : rules) {
    if (!std::isfinite(r.value)) return fail(error, r.name, "must be a finite number");
    const bool below = r.lo_open ? r.value <= r.lo : r.value < r.lo;
    if (below || r.value > r.hi) {
      return fail(error, r.name,
                  std::string("must be in ") + (r.lo_open ? "(" : "[") + fmt(r.lo) + ", " + fmt(r.hi) + "], got " +
                      fmt(r.value));
    }
  }
  if (std::fmod(arc_deg, 22.5) != 0.0) {
    return fail(error, "arc_deg", "must be a multiple of 22.5 (one transducer per 22.5°), got " + fmt(arc_deg));
  }
  if (ring_sides != 0 && (ring_sides < 3 || ring_sides > 64)) {
    return fail(error, "ring_sides", "must be 0 (point emitter) or 3..64, got " + std::to_string(ring_sides));
  }
  // A point emitter has no sides: 0 with the default 4.5 cm sides is a typo, not a robot.
  if (ring_sides == 0 && (ring_side_m != 0.0 || ring_gap_m != 0.0)) {
    return fail(error, "ring_sides",
                "0 (a point emitter) needs ring_side_m 0 and ring_gap_m 0, got " + fmt(ring_side_m) + " and " +
                    fmt(ring_gap_m) + " (a ring has 3..64 sides)");
  }
  if (humidity_pct && !(*humidity_pct >= 0.0 && *humidity_pct <= 100.0)) {
    return fail(error, "humidity_pct", "must be in [0, 100], got " + fmt(*humidity_pct));
  }
  if (absorption_db_per_m &&
      !(std::isfinite(*absorption_db_per_m) && *absorption_db_per_m >= 0.0 && *absorption_db_per_m <= 100.0)) {
    return fail(error, "absorption_db_per_m", "must be in [0, 100], got " + fmt(*absorption_db_per_m));
  }
  if (beam_r0_m && !(std::isfinite(*beam_r0_m) && *beam_r0_m > 0.0 && *beam_r0_m <= 1000.0)) {
    return fail(error, "beam_r0_m", "must be in (0, 1000], got " + fmt(*beam_r0_m));
  }
  if (!transducer_range_m(transducer)) {
    return fail(error, "transducer", "unknown '" + transducer + "' (known: hc-sr04, srf02, long-range)");
  }
  if (beacon_height_m > ceiling_height_m) {
    return fail(error, "beacon_height_m", fmt(beacon_height_m) + " is above ceiling_height_m " + fmt(ceiling_height_m));
  }
  return true;
}

int FloorPlan::room_index(std::string_view id) const {
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (rooms[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::string_view to_string(Power power) { return power == Power::mains ? "mains" : "battery"; }

std::string_view to_string(BeaconStatus status) {
  return status == BeaconStatus::kept ? "kept" : status == BeaconStatus::added ? "new" : "";
}

std::optional<double> transducer_range_m(std::string_view transducer) {
  if (transducer == "hc-sr04") return 9.0;      // seed §9.1: 4.5 m echo range, 9 m one way
  if (transducer == "srf02") return 12.0;       // seed §9.1
  if (transducer == "long-range") return 14.0;  // seed §6.1: up to 14 m sensors
  return std::nullopt;
}

int Beacon::transducer_count() const { return static_cast<int>(std::lround(arc_deg / 22.5)); }

Power power_for(const FloorPlan& plan, Vec2 position) {
  for (const auto& outlet : plan.outlets) {
    if (distance(outlet, position) <= plan.system.cable_reach_m) return Power::mains;
  }
  return Power::battery;
}

}  // namespace sappo::geometry
