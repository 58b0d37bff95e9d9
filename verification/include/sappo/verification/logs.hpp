// Time-of-flight logs and robot paths (docs/spec.md §11), as `sappo simulate` writes them and
// `sappo verify` reads them. Reading is strict: a bad row, an unknown beacon, time going
// backwards or a non-finite value is one Diagnostic naming the file and the line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::verification {

// LOG.csv: cycle,t_s,robot,beacon,tof_us,temperature_c (one row per reading).
struct LogRow {
  long long cycle = 0;
  double t_s = 0.0;
  std::string robot;
  int beacon = -1;  // index in the plan's beacons (the file holds the beacon's id)
  double tof_us = 0.0;
  double temperature_c = 20.0;
};

// PATH.csv: t_s,x,y,heading_deg (heading counter-clockwise from +x).
struct PathPoint {
  double t_s = 0.0;
  double x = 0.0;
  double y = 0.0;
  double heading_deg = 0.0;
};

inline constexpr std::string_view kLogHeader = "cycle,t_s,robot,beacon,tof_us,temperature_c";
inline constexpr std::string_view kPathHeader = "t_s,x,y,heading_deg";

// Beacons are named by their plan ids; `plan` maps them to indices.
geometry::Result<std::vector<LogRow>> parse_log(std::string_view text, const std::string& source,
                                                const geometry::PlanFile& plan);
geometry::Result<std::vector<LogRow>> load_log(const std::string& path, const geometry::PlanFile& plan);
std::string log_to_csv(const std::vector<LogRow>& rows, const geometry::PlanFile& plan);

// Time strictly increasing; positions finite. (Whether a point lies in the house is the
// simulator's business: a truth path may wander.)
geometry::Result<std::vector<PathPoint>> parse_path(std::string_view text, const std::string& source);
geometry::Result<std::vector<PathPoint>> load_path(const std::string& path);
std::string path_to_csv(const std::vector<PathPoint>& path);

// The path's position and heading at time t: linear between rows (heading along the shorter
// turn), clamped at the ends.
PathPoint path_at(const std::vector<PathPoint>& path, double t_s);

}  // namespace sappo::verification
