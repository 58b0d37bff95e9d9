// Sweet Home 3D homes in and out (docs/spec.md §13): a `.sh3d` (a zip holding `Home.xml`), a
// `.sh3x` or a bare `Home.xml` becomes a floor plan of one level; a plan's beacons go back into
// a copy of the home as pieces of furniture, so the user walks through them in 3D.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::sweethome {

struct ImportOptions {
  std::string level;  // a level's name or id; empty: the level with the most room floor area
};

// What the import took from the home and what it left out, for the user to check.
struct ImportSummary {
  std::vector<std::string> levels;  // "name (id)" of every level, in the home's order
  std::string level;                // the level imported ("" for a home without levels)
  int rooms = 0;                    // rooms of the floor plan (pieces of cut rooms counted)
  std::vector<std::string> outdoor_rooms;
  int openings = 0;                 // doors between two rooms
  int doors_outside = 0;            // doors to the outside: no_mount stretches
  int windows = 0;                  // windows: no_mount stretches
  int obstacles = 0;                // obstacles (furniture and partition walls)
  int outlets = 0;
  int beacons = 0;                  // pieces named "... sappo beacon"
  bool rooms_from_walls = false;    // no rooms in the home: found between the walls
  std::vector<std::string> left_out;  // one line per thing not taken, with the reason
  // A few lines for stderr: "imported level 'Level 0': 5 rooms (1 outdoor: Balcony), ...".
  std::string text() const;
};

struct ImportedHome {
  geometry::FloorPlan plan;              // validated by the floor plan reader
  std::vector<geometry::Beacon> beacons; // sappo beacons found in the home (exported ones)
  ImportSummary summary;
};

// Whether `path` names a home rather than a JSON file: by its extension (.sh3d, .sh3x, .xml)
// or, for any other name, by its content (a zip, or XML whose root is <home>).
bool is_home_file(const std::string& path);

// Reads a home and maps the chosen level (§13). Errors name the file, the element (its id or
// name and line) and the rule.
geometry::Result<ImportedHome> import_home(const std::string& path, const ImportOptions& options);
// The same from the text of a Home.xml; `source` names it in messages.
geometry::Result<ImportedHome> import_home_xml(std::string_view xml, const std::string& source,
                                               const ImportOptions& options);

// The name given to a beacon's piece of furniture ("B3 sappo beacon"), and how the importer
// recognises one.
std::string beacon_piece_name(const std::string& beacon_id);
inline constexpr std::string_view kBeaconSuffix = " sappo beacon";

// A copy of the home at `home_path` (every entry, element and attribute kept) with one piece of
// furniture and one label per beacon on the given level ("" : the default level, as imported),
// as the bytes of a .sh3d zip. A serialized `Home` entry is dropped so that Sweet Home 3D reads
// Home.xml. Beacons already in the home from an earlier export are replaced.
geometry::Result<std::string> export_home(const std::string& home_path,
                                          const std::vector<geometry::Beacon>& beacons,
                                          const ImportOptions& options);

}  // namespace sappo::sweethome
