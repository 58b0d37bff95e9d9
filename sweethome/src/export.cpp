// Beacons back into the home (§13): a copy of the home, every entry, element and attribute kept,
// with one piece of furniture (a small box whose model is stored in the zip) and one label per
// beacon, inserted where Sweet Home 3D's DTD puts furniture and labels.
#include <pugixml.hpp>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "archive.hpp"
#include "mapping.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::sweethome {
namespace {

using detail::HomeError;
using geometry::Vec2;

// The beacon's box, centimetres: as wide as four transducers side by side, a hand deep.
constexpr double kBoxWidth = 8.0, kBoxDepth = 4.0, kBoxHeight = 6.0;
constexpr const char* kModelEntry = "sappo/beacon.obj";
constexpr const char* kLabelProperty = "sappo.label";

// A unit box; Sweet Home 3D scales a model to the piece's width, depth and height.
constexpr const char* kBoxObj =
    "# sappo beacon: a box, scaled by Sweet Home 3D to the piece's size\n"
    "v -0.5 0 -0.5\nv 0.5 0 -0.5\nv 0.5 1 -0.5\nv -0.5 1 -0.5\n"
    "v -0.5 0 0.5\nv 0.5 0 0.5\nv 0.5 1 0.5\nv -0.5 1 0.5\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";

std::string number(double v, int decimals) {
  std::string s = geometry::fixed_unsigned_zero(v, decimals);
  // Trailing zeros say nothing; Sweet Home 3D writes its floats the short way too.
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

bool is_ours(const pugi::xml_node& node) {
  const std::string_view name = node.name();
  if (name == "pieceOfFurniture") {
    const std::string n = node.attribute("name").as_string();
    return n.size() >= kBeaconSuffix.size() && n.compare(n.size() - kBeaconSuffix.size(), kBeaconSuffix.size(), kBeaconSuffix) == 0;
  }
  if (name == "label") {
    for (const auto& p : node.children("property")) {
      if (std::string_view(p.attribute("name").as_string()) == kLabelProperty) return true;
    }
  }
  return false;
}

// Removes a node and the indentation before it.
void remove_with_indent(pugi::xml_node parent, pugi::xml_node node) {
  const pugi::xml_node before = node.previous_sibling();
  if (before && before.type() == pugi::node_pcdata) parent.remove_child(before);
  parent.remove_child(node);
}

void add_property(pugi::xml_node node, const std::string& name, const std::string& value) {
  pugi::xml_node p = node.append_child("property");
  p.append_attribute("name") = name.c_str();
  p.append_attribute("value") = value.c_str();
}

std::string export_xml(const std::string& xml, const std::string& source, const std::vector<geometry::Beacon>& beacons,
                       const ImportOptions& options) {
  const detail::Home home = detail::parse_home_xml(xml, source);
  const detail::Level* level = detail::choose_level(home, options);
  pugi::xml_document doc;
  // Whitespace, comments and the declaration are kept so that the copy reads as the original.
  if (!doc.load_buffer(xml.data(), xml.size(), pugi::parse_full | pugi::parse_ws_pcdata, pugi::encoding_auto)) {
    throw HomeError({source, "Home.xml", "malformed XML"});
  }
  pugi::xml_node root = doc.document_element();
  for (pugi::xml_node n = root.first_child(); n;) {
    const pugi::xml_node next = n.next_sibling();
    if (is_ours(n)) remove_with_indent(root, n);
    n = next;
  }
  // Furniture goes before the walls (the DTD's order: furniture, walls, rooms, polylines,
  // dimension lines, labels); labels go last.
  pugi::xml_node before;
  for (const auto& n : root.children()) {
    const std::string_view name = n.name();
    if (name == "wall" || name == "room" || name == "polyline" || name == "dimensionLine" || name == "label") {
      before = n;
      break;
    }
  }
  // Labels go before the whitespace that ends the home, each on a line of its own.
  const pugi::xml_node tail = root.last_child().type() == pugi::node_pcdata ? root.last_child() : pugi::xml_node();
  auto append = [&](const char* element) {
    pugi::xml_node indent = tail ? root.insert_child_before(pugi::node_pcdata, tail) : root.append_child(pugi::node_pcdata);
    indent.set_value("\n  ");
    return root.insert_child_after(element, indent);
  };
  std::set<std::string> ids;
  for (const auto& n : root.children()) ids.insert(n.attribute("id").as_string());
  for (const auto& b : beacons) {
    const double yaw = geometry::deg_to_rad(b.yaw_deg);
    const Vec2 facing{std::cos(yaw), std::sin(yaw)};
    // The box's back on the beacon's point, its front towards the middle of the arc.
    const Vec2 centre = b.position() + (kBoxDepth / 200.0) * facing;
    double angle = std::fmod(geometry::deg_to_rad(-90.0 - b.yaw_deg), 2 * geometry::kPi);
    if (angle < 0) angle += 2 * geometry::kPi;
    std::string id = "sappo-beacon-" + b.id;
    while (ids.count(id)) id += "-";
    ids.insert(id);
    pugi::xml_node piece;
    if (before) {
      piece = root.insert_child_before("pieceOfFurniture", before);
      root.insert_child_before(pugi::node_pcdata, before).set_value("\n  ");
    } else {
      piece = append("pieceOfFurniture");
    }
    piece.append_attribute("id") = id.c_str();
    if (level) piece.append_attribute("level") = level->id.c_str();
    piece.append_attribute("catalogId") = "sappo#beacon";
    piece.append_attribute("name") = beacon_piece_name(b.id).c_str();
    piece.append_attribute("creator") = "sappo";
    piece.append_attribute("model") = kModelEntry;
    piece.append_attribute("x") = number(centre.x * 100.0, 3).c_str();
    piece.append_attribute("y") = number(-centre.y * 100.0, 3).c_str();
    piece.append_attribute("elevation") = number(b.z * 100.0 - kBoxHeight / 2, 3).c_str();
    piece.append_attribute("angle") = number(angle, 7).c_str();
    piece.append_attribute("width") = number(kBoxWidth, 1).c_str();
    piece.append_attribute("depth") = number(kBoxDepth, 1).c_str();
    piece.append_attribute("height") = number(kBoxHeight, 1).c_str();
    piece.append_attribute("movable") = "false";
    piece.append_attribute("color") = "FF1E64C8";
    piece.append_attribute("description") =
        (b.id + ": sappo beacon, " + number(b.arc_deg, 1) + "° arc facing " + number(b.yaw_deg, 1) + "°, " +
         std::string(geometry::to_string(b.power))).c_str();
    add_property(piece, "sappo.room", b.room);
    add_property(piece, "sappo.arc_deg", number(b.arc_deg, 4));
    add_property(piece, "sappo.tilt_deg", number(b.tilt_deg, 4));
    add_property(piece, "sappo.cone_deg", number(b.cone_deg, 4));
    add_property(piece, "sappo.range_m", number(b.range_m, 4));
    add_property(piece, "sappo.transducer", b.transducer);

    // The label floats above the box, a hand in front of it, readable from the room.
    const Vec2 at = b.position() + 0.15 * facing;
    pugi::xml_node label = append("label");
    label.append_attribute("id") = ("sappo-label-" + b.id).c_str();
    if (level) label.append_attribute("level") = level->id.c_str();
    label.append_attribute("x") = number(at.x * 100.0, 3).c_str();
    label.append_attribute("y") = number(-at.y * 100.0, 3).c_str();
    label.append_attribute("angle") = number(angle, 7).c_str();
    label.append_attribute("elevation") = number(b.z * 100.0 + kBoxHeight, 3).c_str();
    label.append_attribute("pitch") = "0";
    label.append_attribute("color") = "FF1E64C8";
    add_property(label, kLabelProperty, b.id);
    label.append_child("text").append_child(pugi::node_pcdata).set_value(b.id.c_str());
  }
  if (!tail) root.append_child(pugi::node_pcdata).set_value("\n");  // the closing tag on its own line
  std::ostringstream out;
  doc.save(out, "", pugi::format_raw, pugi::encoding_utf8);
  return out.str();
}

}  // namespace

geometry::Result<std::string> export_home(const std::string& home_path, const std::vector<geometry::Beacon>& beacons,
                                          const ImportOptions& options) {
  try {
    const std::string bytes = detail::read_bytes(home_path);
    std::vector<detail::ZipEntry> entries;
    if (detail::is_zip(bytes)) {
      entries = detail::read_zip(bytes, home_path);
    } else {
      entries.push_back({"Home.xml", bytes, true, 0});
    }
    const std::string xml = detail::read_home_xml(home_path);  // the same checks as an import
    std::vector<detail::ZipEntry> out;
    for (auto& e : entries) {
      // A serialized Home would win over Home.xml in Sweet Home 3D, and its digests would no
      // longer match: both go.
      if (e.name == "Home" || e.name == "ContentDigests" || e.name == kModelEntry) continue;
      if (e.name == "Home.xml") e.data = export_xml(xml, home_path, beacons, options);
      out.push_back(std::move(e));
    }
    out.push_back({kModelEntry, kBoxObj, true, 0});
    return geometry::Result<std::string>::success(detail::write_zip(out));
  } catch (const HomeError& e) {
    return geometry::Result<std::string>::failure(e.diagnostic);
  }
}

}  // namespace sappo::sweethome
