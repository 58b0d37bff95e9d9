// Reading a Home.xml (Sweet Home 3D's HomeXMLHandler DTD) into the importer's model.
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <sstream>

#include "model.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::sweethome::detail {
namespace {

// Byte offsets (what pugixml reports) to 1-based line numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') breaks_.push_back(i);
    }
  }
  int at(std::ptrdiff_t offset) const {
    const auto it =
        std::lower_bound(breaks_.begin(), breaks_.end(), static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)));
    return static_cast<int>(it - breaks_.begin()) + 1;
  }

 private:
  std::vector<std::size_t> breaks_;
};

struct Reader {
  const std::string& source;
  Lines lines;
  std::size_t points = 0;  // of every room so far

  Where where(const pugi::xml_node& node) const {
    std::string label = node.attribute("id").as_string();
    if (label.empty()) label = node.attribute("name").as_string();
    return {node.name(), label, lines.at(node.offset_debug())};
  }
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& rule) const {
    throw HomeError({source, where(node).text(), rule});
  }
  // A number attribute: `fallback` when absent; a value that is not a finite number, or lies
  // outside ±bound, is an error.
  double number(const pugi::xml_node& node, const char* name, std::optional<double> fallback,
                double bound = limits::kMaxSize_cm) const {
    const pugi::xml_attribute a = node.attribute(name);
    if (!a) {
      if (!fallback) fail(node, std::string("the attribute ") + name + " is required");
      return *fallback;
    }
    const char* text = a.value();
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text, &end);
    while (end && std::isspace(static_cast<unsigned char>(*end))) ++end;
    if (end == text || (end && *end != '\0') || !std::isfinite(v)) {
      fail(node, std::string(name) + "='" + shown(text) + "' is not a number");
    }
    if (std::abs(v) > bound) {
      fail(node, std::string(name) + "='" + shown(text) + "' is outside ±" + geometry::general(bound, 6) +
                     (bound == limits::kMaxCoordinate_cm ? " cm (10 km, the limit for coordinates)" : ""));
    }
    return v;
  }
  double coordinate(const pugi::xml_node& node, const char* name) const {
    return number(node, name, std::nullopt, limits::kMaxCoordinate_cm);
  }
  bool flag(const pugi::xml_node& node, const char* name, bool fallback) const {
    const pugi::xml_attribute a = node.attribute(name);
    return a ? std::string_view(a.value()) == "true" : fallback;
  }
  // A name that becomes a name in the floor plan (a room's, an obstacle's): the floor plan's
  // name rules (valid UTF-8, no control character, at most 200 bytes), checked here where the
  // line is known. Other names and ids (levels, pieces' ids) only reach messages and the import
  // summary, which show them escaped and cut.
  std::string name(const pugi::xml_node& node, const char* attribute) const {
    const std::string value = node.attribute(attribute).as_string();
    if (const std::string why = geometry::name_problem(value); !why.empty())
      fail(node, std::string(attribute) + ": " + why);
    return value;
  }
  void count(const pugi::xml_node& node, std::size_t n, std::size_t limit, const char* what) const {
    if (n > limit)
      fail(node, "the home " + geometry::limits::over_limit(what, static_cast<double>(n), static_cast<double>(limit)));
  }
};

// Groups are flattened: their pieces carry their own absolute position, size and angle. Walked
// with an explicit stack, so that no nesting reaches the call stack; deeper than the limit is refused.
void read_pieces(Reader& r, const pugi::xml_node& top, Home& home) {
  struct Open {
    pugi::xml_node next;  // the next child to visit
    std::string level;
    bool visible;
  };
  std::vector<Open> stack;
  auto visit = [&](const pugi::xml_node& node, const std::string& group_level, bool group_visible) {
    const std::string_view kind = node.name();
    if (kind == "furnitureGroup") {
      if (static_cast<int>(stack.size()) >= limits::kMaxGroupDepth) {
        r.fail(node, "furniture groups nested deeper than the limit of " + std::to_string(limits::kMaxGroupDepth));
      }
      const std::string level = node.attribute("level") ? node.attribute("level").as_string() : group_level;
      stack.push_back({node.first_child(), level, group_visible && r.flag(node, "visible", true)});
      return;
    }
    if (kind != "pieceOfFurniture" && kind != "doorOrWindow" && kind != "light") return;
    r.count(node, home.pieces.size() + 1, limits::kMaxPieces, "pieces of furniture, doors, windows and lights");
    Piece p;
    p.kind = kind == "doorOrWindow" ? Piece::Kind::door_or_window
             : kind == "light"      ? Piece::Kind::light
                                    : Piece::Kind::furniture;
    p.id = node.attribute("id").as_string();
    p.name = r.name(node, "name");
    p.catalog_id = node.attribute("catalogId").as_string();
    p.description = node.attribute("description").as_string();
    p.level = node.attribute("level") ? node.attribute("level").as_string() : group_level;
    p.centre = {r.coordinate(node, "x"), r.coordinate(node, "y")};
    p.elevation = r.number(node, "elevation", 0.0);
    p.width = r.number(node, "width", std::nullopt);
    p.depth = r.number(node, "depth", std::nullopt);
    p.height = r.number(node, "height", std::nullopt);
    p.angle = r.number(node, "angle", 0.0, 1e3);
    p.visible = group_visible && r.flag(node, "visible", true);
    p.door_or_window_flag = r.flag(node, "doorOrWindow", false);
    p.wall_thickness = r.number(node, "wallThickness", 1.0, 1e3);
    p.wall_distance = r.number(node, "wallDistance", 0.0, 1e3);
    for (const auto& prop : node.children("property")) {
      p.properties[prop.attribute("name").as_string()] = prop.attribute("value").as_string();
    }
    p.where = r.where(node);
    home.pieces.push_back(std::move(p));
  };
  visit(top, "", true);
  while (!stack.empty()) {
    Open& open = stack.back();
    if (!open.next) {
      stack.pop_back();
      continue;
    }
    const pugi::xml_node node = open.next;
    open.next = node.next_sibling();
    const std::string level = open.level;  // copied: visit may grow the stack
    visit(node, level, open.visible);
  }
}

}  // namespace

std::string_view utf8_prefix(std::string_view text, std::size_t n) {
  if (text.size() <= n) return text;
  // Not inside a UTF-8 sequence: back to the start of the character.
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n);
}

std::string shown(std::string_view text) {
  if (text.size() <= limits::kMaxShownNameBytes) return std::string(text);
  return std::string(utf8_prefix(text, limits::kMaxShownNameBytes)) + "… (" + std::to_string(text.size()) + " bytes)";
}

std::string Where::text() const {
  std::string s = element;
  if (!label.empty()) s += " '" + shown(label) + "'";
  return line > 0 ? s + " (line " + std::to_string(line) + ")" : s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::vector<Vec2> Piece::corners() const {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> out;
  for (const Vec2 local : {Vec2{-width / 2, -depth / 2}, Vec2{width / 2, -depth / 2}, Vec2{width / 2, depth / 2},
                           Vec2{-width / 2, depth / 2}}) {
    // Sweet Home 3D turns pieces by `angle` in its own frame (clockwise on the screen).
    out.push_back({centre.x + local.x * c - local.y * s, centre.y + local.x * s + local.y * c});
  }
  return out;
}

std::string utf8_home_xml(std::string_view xml, const std::string& source) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(xml.data(), xml.size(), pugi::parse_full | pugi::parse_ws_pcdata, pugi::encoding_auto);
  if (parsed.encoding == pugi::encoding_utf8) return std::string(xml);
  if (!parsed) {
    throw HomeError({source, "character " + std::to_string(parsed.offset + 1) + " (a UTF-16 or UTF-32 text)",
                     std::string("malformed XML: ") + parsed.description()});
  }
  // Every node kept (whitespace, comments, the declaration), so that lines stay where they were.
  for (pugi::xml_node n = doc.first_child(); n; n = n.next_sibling()) {
    if (n.type() == pugi::node_declaration && n.attribute("encoding")) n.attribute("encoding").set_value("UTF-8");
  }
  std::ostringstream out;
  doc.save(out, "", pugi::format_raw, pugi::encoding_utf8);
  return out.str();
}

Home parse_home_xml(std::string_view original, const std::string& source) {
  const std::string xml = utf8_home_xml(original, source);
  pugi::xml_document doc;
  // parse_full, as the export parses: a declaration or a processing instruction that only the
  // export would look at is malformed for every command alike.
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_full, pugi::encoding_utf8);
  Reader r{source, Lines(xml)};
  if (!parsed) {
    const int line = r.lines.at(parsed.offset);
    throw HomeError({source, "line " + std::to_string(line), std::string("malformed XML: ") + parsed.description()});
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "home") {
    throw HomeError({source, shown(root.name()) + " (line " + std::to_string(r.lines.at(root.offset_debug())) + ")",
                     "not a Sweet Home 3D Home.xml: the root element must be <home>"});
  }
  Home home;
  home.source = source;
  home.name = root.attribute("name").as_string();
  home.wall_height = r.number(root, "wallHeight", 250.0);
  for (const auto& node : root.children()) {
    const std::string_view kind = node.name();
    if (kind == "compass") {
      home.north_direction = r.number(node, "northDirection", 0.0, 1e3);
    } else if (kind == "level") {
      r.count(node, home.levels.size() + 1, limits::kMaxLevels, "levels");
      Level l;
      l.id = node.attribute("id").as_string();
      l.name = node.attribute("name").as_string();
      l.elevation = r.number(node, "elevation", 0.0);
      l.height = r.number(node, "height", home.wall_height);
      l.elevation_index = static_cast<int>(r.number(node, "elevationIndex", -1.0));
      l.where = r.where(node);
      home.levels.push_back(std::move(l));
    } else if (kind == "wall") {
      r.count(node, home.walls.size() + 1, limits::kMaxWalls, "walls");
      Wall w;
      w.id = r.name(node, "id");
      w.level = node.attribute("level").as_string();
      w.start = {r.coordinate(node, "xStart"), r.coordinate(node, "yStart")};
      w.end = {r.coordinate(node, "xEnd"), r.coordinate(node, "yEnd")};
      w.thickness = r.number(node, "thickness", std::nullopt);
      // A sloping wall is as tall as its higher end, for what it hides.
      const double h = r.number(node, "height", home.wall_height);
      w.height = std::max(h, r.number(node, "heightAtEnd", h));
      if (node.attribute("arcExtent")) w.arc_extent = r.number(node, "arcExtent", 0.0, 2 * geometry::kPi);
      w.joined_at_start = !std::string_view(node.attribute("wallAtStart").as_string()).empty();
      w.joined_at_end = !std::string_view(node.attribute("wallAtEnd").as_string()).empty();
      w.where = r.where(node);
      home.walls.push_back(std::move(w));
    } else if (kind == "room") {
      r.count(node, home.rooms.size() + 1, limits::kMaxRooms, "rooms");
      Room room;
      room.id = node.attribute("id").as_string();
      room.name = r.name(node, "name");
      room.level = node.attribute("level").as_string();
      room.floor_visible = r.flag(node, "floorVisible", true);
      room.ceiling_visible = r.flag(node, "ceilingVisible", true);
      for (const auto& p : node.children("point")) {
        r.count(node, room.points.size() + 1, limits::kMaxRoomPoints, "points in one room");
        r.count(node, ++r.points, limits::kMaxPoints, "room points");
        room.points.push_back({r.coordinate(p, "x"), r.coordinate(p, "y")});
      }
      room.where = r.where(node);
      home.rooms.push_back(std::move(room));
    } else {
      read_pieces(r, node, home);
    }
  }
  return home;
}

}  // namespace sappo::sweethome::detail
