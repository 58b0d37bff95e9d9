// The limits on what a user's file or flag may hold (docs/spec.md §14, README "Limits").
//
// Each one is far above anything a real house needs (a 200-room building with 600 beacons is
// well inside all of them) and low enough that the work and memory it allows stay bounded, so
// that a hostile or broken input gets an exit-2 message naming the limit and the value before
// anything is allocated for it, instead of exhausting the machine.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace sappo::geometry::limits {

// Files.
inline constexpr std::size_t kMaxJsonFileBytes = 64u << 20;  // floor plans, beacons, plans
inline constexpr std::size_t kMaxCsvFileBytes = 512u << 20;  // logs and paths
inline constexpr int kMaxJsonDepth = 64;                     // nested objects and arrays
// Values in one JSON document (a 200-room plan holds some 35 000): the DOM stays near 100 MB.
inline constexpr std::size_t kMaxJsonValues = 2000000;

// Coordinates: every x and y, in metres, lies within ±kMaxCoordinate_m of the origin (a 20 km
// square): there the robot's single-precision float still holds every millimetre (it stops at
// ±16.7 km), and the polygon checks' fixed-point grid and the clipping stay exact.
inline constexpr double kMaxCoordinate_m = 10000.0;

// A floor plan.
inline constexpr std::size_t kMaxRooms = 5000;
inline constexpr std::size_t kMaxRingVertices = 5000;     // one room's or obstacle's polygon
inline constexpr std::size_t kMaxTotalVertices = 200000;  // every polygon of the plan
inline constexpr std::size_t kMaxObstaclesPerRoom = 1000;
inline constexpr std::size_t kMaxOpenings = 20000;
inline constexpr std::size_t kMaxOutlets = 20000;
inline constexpr std::size_t kMaxNoMountPerRoom = 1000;
inline constexpr double kMaxObstacleHeight_m = 100.0;

// Beacons (a plan or a beacon file).
inline constexpr std::size_t kMaxBeacons = 10000;
inline constexpr double kMaxBeaconRange_m = 100.0;  // the same cap as system.range_m
inline constexpr double kMaxYaw_deg = 720.0;        // yaw_deg within ±720: two turns either way

// Paths, logs and simulations.
inline constexpr std::size_t kMaxPathPoints = 1000000;
inline constexpr double kMaxPathSpan_s = 86400.0;  // a day, as `simulate --duration`
inline constexpr double kMaxTime_s = 1e9;          // |t_s| of a path or log row (31 years)
// Headings may wind up over a long walk (a truth file keeps them unwrapped), but not without end.
inline constexpr double kMaxHeading_deg = 1e6;
// `simulate` and `verify` stream: memory follows the house and the robots, not the bursts or
// the rows. These bound the time and the disk a file or a flag can ask for: kMaxBursts on the
// example house is a simulation of 2.3 min of CPU and a log of 1 GB (README).
inline constexpr std::size_t kMaxBursts = 10000000;    // one simulation: over 3 days at 30 ms a burst
inline constexpr std::size_t kMaxLogRows = 200000000;  // a log or a truth: 20 readings a burst of the largest
inline constexpr std::size_t kMaxLogFileBytes = std::size_t{16} << 30;  // 16 GiB: a log or a truth
inline constexpr std::size_t kMaxLogRobots = 64;

// Grids (coverage --cell, render --cell, simulate --path grid:S): cells over the rooms' extents.
inline constexpr double kMaxGridCells = 5e7;

// Names a user gives (ids, names, the robot) go into files, headers and the terminal.
inline constexpr std::size_t kMaxNameBytes = 200;

// The message for a count over its limit: "has 6000 rooms, more than the limit of 5000".
std::string over_limit(std::string_view what, double value, double limit);

}  // namespace sappo::geometry::limits

namespace sappo::geometry {

// Why `name` cannot be a name (empty is the caller's business): a control character such as a
// newline or a terminal escape, or more than kMaxNameBytes bytes; an empty string when it is fine.
std::string name_problem(std::string_view name);

// `text` with every control character shown as an escape (\n, \t, \x1b), for printing a name
// the user gave into report.md or the terminal without letting it move the cursor or the lines.
std::string printable(std::string_view text);

}  // namespace sappo::geometry
