// Sweet Home 3D homes in and out (docs/spec.md §13): a `.sh3d` (a zip holding `Home.xml`), a
// `.sh3x` or a bare `Home.xml` becomes a floor plan of one level; a plan's beacons go back into
// a copy of the home as pieces of furniture, so the user walks through them in 3D.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::sweethome {

// What a home file may ask of the reader (docs/spec.md §13, "Limits"), each checked before the
// work it would cost; over one is exit 2 naming the element and its line. Coordinates and sizes
// have the floor plans' ±10 km (geometry/limits.hpp), in Sweet Home 3D's centimetres.
namespace limits {
inline constexpr std::uint64_t kMaxHomeFileBytes = std::uint64_t{4} << 30;  // the .sh3d file itself
inline constexpr std::uint64_t kMaxZipEntries = 20000;                      // models, textures, icons
inline constexpr std::uint64_t kMaxZipEntryBytes = std::uint64_t{4} << 30;  // any entry, as declared
inline constexpr std::uint64_t kMaxHomeXmlBytes = std::uint64_t{64} << 20;  // Home.xml, like a JSON input
inline constexpr int kMaxGroupDepth = 100;                                  // furniture groups inside groups
inline constexpr std::size_t kMaxRooms = 5000;                              // <room> elements, every level
inline constexpr std::size_t kMaxRoomPoints = 5000;                         // points of one room
inline constexpr std::size_t kMaxPoints = 200000;                           // points of every room
inline constexpr std::size_t kMaxWalls = 20000;
inline constexpr std::size_t kMaxPieces = 50000;  // furniture, doors, windows and lights, grouped or not
inline constexpr std::size_t kMaxLevels = 1000;
inline constexpr double kMaxCoordinate_cm = 1e6;  // every x, y: ±10 km
inline constexpr double kMaxSize_cm = 1e6;        // widths, depths, heights, thicknesses, elevations
inline constexpr int kMaxArcChords = 720;         // an arc wall's outline, whatever its extent or radius
// What the import summary prints: names cut to this many bytes, and at most this many lines of
// what was left out (then a count of the rest).
inline constexpr std::size_t kMaxShownNameBytes = 80;
inline constexpr std::size_t kMaxLeftOutLines = 30;
}  // namespace limits

struct ImportOptions {
  std::string level;  // a level's name or id; empty: the level with the most room floor area
};

// What the import took from the home and what it left out, for the user to check.
struct ImportSummary {
  std::vector<std::string> levels;  // "name (id)" of every level, in the home's order
  std::string level;                // the level imported ("" for a home without levels)
  int rooms = 0;                    // rooms of the floor plan (pieces of cut rooms counted)
  std::vector<std::string> outdoor_rooms;
  int openings = 0;       // doors between two rooms
  int doors_outside = 0;  // doors to the outside: no_mount stretches
  int windows = 0;        // windows: no_mount stretches
  int obstacles = 0;      // obstacles (furniture and partition walls)
  int outlets = 0;
  int beacons = 0;                    // pieces named "... sappo beacon"
  bool rooms_from_walls = false;      // no rooms in the home: found between the walls
  std::vector<std::string> left_out;  // one line per thing not taken, with the reason
  // A few lines for stderr: "imported level 'Level 0': 5 rooms (1 outdoor: Balcony), ...".
  std::string text() const;
};

struct ImportedHome {
  geometry::FloorPlan plan;               // validated by the floor plan reader
  std::vector<geometry::Beacon> beacons;  // sappo beacons found in the home (exported ones)
  ImportSummary summary;
};

// Whether `path` holds a home rather than JSON, by its content, the same for every command: a
// zip, or XML whose root element is <home> (in any encoding pugixml reads, after any prolog);
// JSON is JSON whatever its name. Content that is neither (empty, unreadable, garbage) goes by
// the name: .sh3d, .sh3x and .xml to the home reader, whose message then says what is wrong.
bool is_home_file(const std::string& path);

// Reads a home and maps the chosen level (§13). Errors name the file, the element (its id or
// name and line) and the rule.
geometry::Result<ImportedHome> import_home(const std::string& path, const ImportOptions& options);
// The same from the text of a Home.xml; `source` names it in messages.
geometry::Result<ImportedHome> import_home_xml(std::string_view xml, const std::string& source,
                                               const ImportOptions& options);
// The same from the bytes of a home file (a zip or a bare Home.xml).
geometry::Result<ImportedHome> import_home_bytes(std::string_view bytes, const std::string& source,
                                                 const ImportOptions& options);

// The name given to a beacon's piece of furniture ("B3 sappo beacon"), and how the importer
// recognises one.
std::string beacon_piece_name(const std::string& beacon_id);
inline constexpr std::string_view kBeaconSuffix = " sappo beacon";

// A copy of the home at `home_path` (every entry, element and attribute kept) with one piece of
// furniture and one label per beacon of `plan` on the given level ("": the default level, as
// imported), written as a .sh3d zip to `out_path`, a new file. The plan must belong to the home:
// its rooms are the level's rooms, as an import makes them. Entries other than Home.xml are
// copied as their compressed bytes, never decompressed. A serialized `Home` entry is dropped so
// that Sweet Home 3D reads Home.xml. Beacons already in the home from an earlier export are
// replaced, wherever they sit (in furniture groups too). The value is the number of beacons
// written; the written home is read back and its beacons checked before it is accepted.
geometry::Result<int> export_home(const std::string& home_path, const geometry::PlanFile& plan,
                                  const ImportOptions& options, const std::string& out_path);
// The same from and to bytes in memory (the fuzzers, the tests).
geometry::Result<std::string> export_home_bytes(std::string_view home_bytes, const std::string& source,
                                                const geometry::PlanFile& plan, const ImportOptions& options);

}  // namespace sappo::sweethome
