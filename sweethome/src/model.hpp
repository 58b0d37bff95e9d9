// The parts of a Home.xml the importer uses, as read (internal header). Coordinates stay in
// Sweet Home 3D's frame (centimetres, y down the screen) until the mapping turns them into the
// floor plan's (metres, y north): one conversion, in one place (plan_point).
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/result.hpp"
#include "sappo/geometry/types.hpp"

namespace sappo::sweethome::detail {

using geometry::Vec2;

// Bad input: thrown inside the importer, returned to the caller as the Result's Diagnostic.
struct HomeError : std::runtime_error {
  geometry::Diagnostic diagnostic;
  explicit HomeError(geometry::Diagnostic d) : std::runtime_error(d.str()), diagnostic(std::move(d)) {}
};

// An element of the home as messages name it: "room 'Kitchen' (line 42)".
struct Where {
  std::string element;
  std::string label;  // id or name; may be empty
  int line = 0;
  std::string text() const;
};

struct Level {
  std::string id, name;
  double elevation = 0, height = 250;
  int elevation_index = -1;
  Where where;
};

struct Wall {
  std::string id, level;
  Vec2 start, end;  // cm, Sweet Home 3D frame
  double thickness = 0, height = 0;
  std::optional<double> arc_extent;  // radians
  bool joined_at_start = false, joined_at_end = false;
  Where where;
};

struct Room {
  std::string id, name, level;
  std::vector<Vec2> points;  // cm, Sweet Home 3D frame
  bool floor_visible = true, ceiling_visible = true;
  Where where;
};

struct Piece {
  enum class Kind { furniture, door_or_window, light } kind = Kind::furniture;
  std::string id, name, catalog_id, level, description;
  Vec2 centre;                                                        // cm, Sweet Home 3D frame
  double elevation = 0, width = 0, depth = 0, height = 0, angle = 0;  // cm, radians
  bool visible = true;
  bool door_or_window_flag = false;              // the doorOrWindow attribute of a plain piece
  double wall_thickness = 1, wall_distance = 0;  // fractions of the depth
  std::map<std::string, std::string> properties;
  Where where;
  // The corners of its footprint, cm, Sweet Home 3D frame: back left, back right, front right,
  // front left (the piece's back is its local -y side).
  std::vector<Vec2> corners() const;
};

struct Home {
  std::string source;  // file name for messages
  std::string name;
  double wall_height = 250;
  std::optional<double> north_direction;  // the compass's northDirection, radians
  std::vector<Level> levels;
  std::vector<Wall> walls;
  std::vector<Room> rooms;    // in drawing order: later ones lie on top
  std::vector<Piece> pieces;  // groups flattened, in file order
};

// Parses a Home.xml; malformed XML, a missing required attribute or anything over the limits
// (sappo/sweethome/home.hpp) throws HomeError naming the element and its line.
Home parse_home_xml(std::string_view xml, const std::string& source);
// A Home.xml in UTF-8: as it is when it is UTF-8 already, else converted (UTF-16, UTF-32,
// Latin-1) with every node kept, so that line numbers and the export's copy stay right.
std::string utf8_home_xml(std::string_view xml, const std::string& source);
// A name as messages and the summary show it: cut to a few dozen bytes, with its length.
std::string shown(std::string_view text);
// At most `n` bytes of `text`, never cutting a UTF-8 sequence in two.
std::string_view utf8_prefix(std::string_view text, std::size_t n);

// Sweet Home 3D's plan point (cm, y down) as a floor plan point (m, y north).
inline Vec2 plan_point(Vec2 p) { return {p.x / 100.0, -p.y / 100.0}; }

// Lower-case ASCII copy, for matching names and catalog ids.
std::string lower(std::string_view s);

}  // namespace sappo::sweethome::detail
