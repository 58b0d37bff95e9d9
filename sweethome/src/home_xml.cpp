// Reading a Home.xml (Sweet Home 3D's HomeXMLHandler DTD) into the importer's model.
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "model.hpp"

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
    const auto it = std::lower_bound(breaks_.begin(), breaks_.end(), static_cast<std::size_t>(std::max<std::ptrdiff_t>(offset, 0)));
    return static_cast<int>(it - breaks_.begin()) + 1;
  }

 private:
  std::vector<std::size_t> breaks_;
};

struct Reader {
  const std::string& source;
  Lines lines;

  Where where(const pugi::xml_node& node) const {
    std::string label = node.attribute("id").as_string();
    if (label.empty()) label = node.attribute("name").as_string();
    return {node.name(), label, lines.at(node.offset_debug())};
  }
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& rule) const {
    throw HomeError({source, where(node).text(), rule});
  }
  // A number attribute: `fallback` when absent; a value that is not a finite number is an error.
  double number(const pugi::xml_node& node, const char* name, std::optional<double> fallback) const {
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
      fail(node, std::string(name) + "='" + text + "' is not a number");
    }
    return v;
  }
  bool flag(const pugi::xml_node& node, const char* name, bool fallback) const {
    const pugi::xml_attribute a = node.attribute(name);
    return a ? std::string_view(a.value()) == "true" : fallback;
  }
};

void read_piece(const Reader& r, const pugi::xml_node& node, Home& home, const std::string& group_level,
                bool group_visible) {
  const std::string_view kind = node.name();
  if (kind == "furnitureGroup") {
    // Groups are flattened: their pieces carry their own absolute position, size and angle.
    const std::string level = node.attribute("level") ? node.attribute("level").as_string() : group_level;
    const bool visible = group_visible && r.flag(node, "visible", true);
    for (const auto& child : node.children()) read_piece(r, child, home, level, visible);
    return;
  }
  if (kind != "pieceOfFurniture" && kind != "doorOrWindow" && kind != "light") return;
  Piece p;
  p.kind = kind == "doorOrWindow" ? Piece::Kind::door_or_window
           : kind == "light"      ? Piece::Kind::light
                                  : Piece::Kind::furniture;
  p.id = node.attribute("id").as_string();
  p.name = node.attribute("name").as_string();
  p.catalog_id = node.attribute("catalogId").as_string();
  p.description = node.attribute("description").as_string();
  p.level = node.attribute("level") ? node.attribute("level").as_string() : group_level;
  p.centre = {r.number(node, "x", std::nullopt), r.number(node, "y", std::nullopt)};
  p.elevation = r.number(node, "elevation", 0.0);
  p.width = r.number(node, "width", std::nullopt);
  p.depth = r.number(node, "depth", std::nullopt);
  p.height = r.number(node, "height", std::nullopt);
  p.angle = r.number(node, "angle", 0.0);
  p.visible = group_visible && r.flag(node, "visible", true);
  p.door_or_window_flag = r.flag(node, "doorOrWindow", false);
  p.wall_thickness = r.number(node, "wallThickness", 1.0);
  p.wall_distance = r.number(node, "wallDistance", 0.0);
  for (const auto& prop : node.children("property")) {
    p.properties[prop.attribute("name").as_string()] = prop.attribute("value").as_string();
  }
  p.where = r.where(node);
  home.pieces.push_back(std::move(p));
}

}  // namespace

std::string Where::text() const {
  std::string s = element;
  if (!label.empty()) s += " '" + label + "'";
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

Home parse_home_xml(std::string_view xml, const std::string& source) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default, pugi::encoding_auto);
  Reader r{source, Lines(xml)};
  if (!parsed) {
    const int line = r.lines.at(parsed.offset);
    throw HomeError({source, "line " + std::to_string(line), std::string("malformed XML: ") + parsed.description()});
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "home") {
    throw HomeError({source, std::string(root.name()) + " (line " + std::to_string(r.lines.at(root.offset_debug())) + ")",
                     "not a Sweet Home 3D Home.xml: the root element must be <home>"});
  }
  Home home;
  home.source = source;
  home.name = root.attribute("name").as_string();
  home.wall_height = r.number(root, "wallHeight", 250.0);
  for (const auto& node : root.children()) {
    const std::string_view kind = node.name();
    if (kind == "compass") {
      home.north_direction = r.number(node, "northDirection", 0.0);
    } else if (kind == "level") {
      Level l;
      l.id = node.attribute("id").as_string();
      l.name = node.attribute("name").as_string();
      l.elevation = r.number(node, "elevation", 0.0);
      l.height = r.number(node, "height", home.wall_height);
      l.elevation_index = static_cast<int>(r.number(node, "elevationIndex", -1.0));
      l.where = r.where(node);
      home.levels.push_back(std::move(l));
    } else if (kind == "wall") {
      Wall w;
      w.id = node.attribute("id").as_string();
      w.level = node.attribute("level").as_string();
      w.start = {r.number(node, "xStart", std::nullopt), r.number(node, "yStart", std::nullopt)};
      w.end = {r.number(node, "xEnd", std::nullopt), r.number(node, "yEnd", std::nullopt)};
      w.thickness = r.number(node, "thickness", std::nullopt);
      // A sloping wall is as tall as its higher end, for what it hides.
      const double h = r.number(node, "height", home.wall_height);
      w.height = std::max(h, r.number(node, "heightAtEnd", h));
      if (node.attribute("arcExtent")) w.arc_extent = r.number(node, "arcExtent", 0.0);
      w.joined_at_start = !std::string_view(node.attribute("wallAtStart").as_string()).empty();
      w.joined_at_end = !std::string_view(node.attribute("wallAtEnd").as_string()).empty();
      w.where = r.where(node);
      home.walls.push_back(std::move(w));
    } else if (kind == "room") {
      Room room;
      room.id = node.attribute("id").as_string();
      room.name = node.attribute("name").as_string();
      room.level = node.attribute("level").as_string();
      room.floor_visible = r.flag(node, "floorVisible", true);
      room.ceiling_visible = r.flag(node, "ceilingVisible", true);
      for (const auto& p : node.children("point")) {
        room.points.push_back({r.number(p, "x", std::nullopt), r.number(p, "y", std::nullopt)});
      }
      room.where = r.where(node);
      home.rooms.push_back(std::move(room));
    } else {
      read_piece(r, node, home, "", true);
    }
  }
  return home;
}

}  // namespace sappo::sweethome::detail
