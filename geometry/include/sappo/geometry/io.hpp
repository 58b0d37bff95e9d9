// Reading and validating `sappo-floorplan` v1 (SPEC §4) and `sappo-beacons` v1 (SPEC §5).
//
// Every rule a user can break gives one Diagnostic naming the file, the JSON path and the rule
// ("house.json: rooms[2].polygon: self-intersecting: edge 1-2 crosses edge 3-4 at (2, 1)").
// Unknown keys are warnings. Nothing is repaired silently: input that is accepted is used as
// given, except that rings are re-oriented counter-clockwise and a repeated closing vertex is
// dropped, both of which leave the polygon itself unchanged.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::geometry {

// Reads a file; a file that cannot be read is an error naming it.
Result<FloorPlan> load_floorplan(const std::string& path);
Result<FloorPlan> parse_floorplan(std::string_view text, const std::string& source);

// Beacons are checked against the floor plan they will be evaluated in; missing fields take
// the plan's `system` values and SPEC §2 defaults, power follows the outlets when not given.
Result<std::vector<Beacon>> load_beacons(const std::string& path, const FloorPlan& plan);
Result<std::vector<Beacon>> parse_beacons(std::string_view text, const std::string& source, const FloorPlan& plan);

// The geometric rules for one beacon (in its room, not inside an obstacle taller than it,
// not on an opening, arc facing into the room when on a wall). Returns the broken rule.
std::optional<std::string> check_beacon_placement(const FloorPlan& plan, const Beacon& beacon);

// Writes a floor plan as a `sappo-floorplan` v1 document (every system parameter spelled out).
std::string floorplan_to_json(const FloorPlan& plan);

// Writes beacons as a `sappo-beacons` v1 document with every field filled.
std::string beacons_to_json(const std::vector<Beacon>& beacons);

// Text of a whole file, or nullopt when it cannot be read.
std::optional<std::string> read_text_file(const std::string& path);

// The one way a user's input file is read: only a regular file (not a directory, a device such
// as /dev/zero, or a FIFO that would wait for a writer forever) of at most `max_bytes`, checked
// before anything is read. The error's path is "(file)" and its message the reason.
Result<std::string> read_input_file(const std::string& path, std::size_t max_bytes);
// The same checks for a file read as a stream (a log of any length): an open descriptor the
// caller closes, or the error.
Result<int> open_input_file(const std::string& path, std::size_t max_bytes);

}  // namespace sappo::geometry
