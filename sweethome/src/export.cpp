// Beacons back into the home (§13): a copy of the home, every entry, element and attribute kept,
// with one piece of furniture (a small box whose model is stored in the zip) and one label per
// beacon, inserted where Sweet Home 3D's DTD puts furniture and labels.
#include <pugixml.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "archive.hpp"
#include "mapping.hpp"
#include "sappo/geometry/io.hpp"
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
    return n.size() >= kBeaconSuffix.size() &&
           n.compare(n.size() - kBeaconSuffix.size(), kBeaconSuffix.size(), kBeaconSuffix) == 0;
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

bool has_elements(const pugi::xml_node& node) {
  for (const auto& c : node.children()) {
    if (c.type() == pugi::node_element) return true;
  }
  return false;
}

// Removes an earlier export's beacons and labels wherever they sit: at the top, or inside
// furniture groups (the user may have grouped a beacon with a shelf), found with an explicit
// stack. A group left empty goes too: Sweet Home 3D has no empty groups.
void remove_ours(pugi::xml_node root) {
  std::vector<pugi::xml_node> ours, stack{root};
  while (!stack.empty()) {
    const pugi::xml_node n = stack.back();
    stack.pop_back();
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      if (is_ours(c)) {
        ours.push_back(c);
      } else if (std::string_view(c.name()) == "furnitureGroup") {
        stack.push_back(c);
      }
    }
  }
  for (const pugi::xml_node n : ours) {
    pugi::xml_node parent = n.parent();
    remove_with_indent(parent, n);
    while (parent != root && std::string_view(parent.name()) == "furnitureGroup" && !has_elements(parent)) {
      const pugi::xml_node up = parent.parent();
      remove_with_indent(up, parent);
      parent = up;
    }
  }
}

void add_property(pugi::xml_node node, const std::string& name, const std::string& value) {
  pugi::xml_node p = node.append_child("property");
  p.append_attribute("name") = name.c_str();
  p.append_attribute("value") = value.c_str();
}

// `xml` is the home's Home.xml in UTF-8 (utf8_home_xml), already read by the importer.
std::string export_xml(const std::string& xml, const std::string& source, const std::vector<geometry::Beacon>& beacons,
                       const ImportOptions& options) {
  const detail::Home home = detail::parse_home_xml(xml, source);
  const detail::Level* level = detail::choose_level(home, options);
  pugi::xml_document doc;
  // Whitespace, comments and the declaration are kept so that the copy reads as the original.
  if (!doc.load_buffer(xml.data(), xml.size(), pugi::parse_full | pugi::parse_ws_pcdata, pugi::encoding_utf8)) {
    throw HomeError({source, "Home.xml", "malformed XML"});
  }
  pugi::xml_node root = doc.document_element();
  remove_ours(root);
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
    pugi::xml_node indent =
        tail ? root.insert_child_before(pugi::node_pcdata, tail) : root.append_child(pugi::node_pcdata);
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
    piece.append_attribute("description") = (b.id + ": sappo beacon, " + number(b.arc_deg, 1) + "° arc facing " +
                                             number(b.yaw_deg, 1) + "°, " + std::string(geometry::to_string(b.power)))
                                                .c_str();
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

// The plan must be one made from this home's level: the same rooms (ids), with the same
// outlines within a centimetre. Else its beacons would land in rooms the home does not have.
void check_plan_belongs(const ImportedHome& home, const geometry::PlanFile& plan, const std::string& source) {
  const std::string where = home.summary.level.empty() ? "home" : "level '" + detail::shown(home.summary.level) + "'";
  const std::string advice =
      ": the plan was made for another home or level (plan this home, or export into the home "
      "and level the plan was made from)";
  auto room_list = [&] {
    std::string list;
    for (std::size_t i = 0; i < home.plan.rooms.size() && i < 10; ++i) list += (i ? ", " : "") + home.plan.rooms[i].id;
    if (home.plan.rooms.size() > 10) list += ", ...";
    return list;
  };
  for (const auto& room : plan.floorplan.rooms) {
    const int k = home.plan.room_index(room.id);
    if (k < 0) {
      throw HomeError(
          {source, where,
           "the plan's room '" + detail::shown(room.id) + "' is not one of its rooms (" + room_list() + ")" + advice});
    }
    const geometry::Ring& ours = home.plan.rooms[static_cast<std::size_t>(k)].polygon;
    bool same = ours.size() == room.polygon.size();
    for (std::size_t i = 0; same && i < ours.size(); ++i) same = geometry::distance(ours[i], room.polygon[i]) <= 0.01;
    if (!same)
      throw HomeError(
          {source, where, "the plan's room '" + detail::shown(room.id) + "' has another outline here" + advice});
  }
  if (home.plan.rooms.size() != plan.floorplan.rooms.size()) {
    for (const auto& room : home.plan.rooms) {
      if (plan.floorplan.room_index(room.id) < 0) {
        throw HomeError({source, where, "its room '" + detail::shown(room.id) + "' is not in the plan" + advice});
      }
    }
  }
}

// The new Home.xml: the plan checked against the home first, and the result read back as every
// command will read it, its beacons through the beacon rules.
std::string exported_xml(const std::string& xml_utf8, const std::string& source, const geometry::PlanFile& plan,
                         const ImportOptions& options) {
  auto imported = import_home_xml(xml_utf8, source, options);
  if (!imported.ok()) throw HomeError(*imported.error);
  check_plan_belongs(*imported.value, plan, source);
  std::string out = export_xml(xml_utf8, source, plan.beacons, options);
  auto again = import_home_xml(out, source, options);
  std::string why = again.ok() ? "" : again.error->str();
  if (again.ok()) {
    auto beacons = geometry::parse_beacons(geometry::beacons_to_json(again.value->beacons), source, again.value->plan);
    if (!beacons.ok())
      why = beacons.error->str();
    else if (beacons.value->size() != plan.beacons.size())
      why = "the beacons read back are not the plan's";
  }
  if (!why.empty())
    throw HomeError({source, "export", "the exported home would not read back (" + why + "); please report this home"});
  return out;
}

// Entries of the home go into the new archive as they are (raw compressed bytes), but for
// Home.xml (replaced), a serialized Home and its digests (which would win over Home.xml in
// Sweet Home 3D, and no longer match) and an earlier export's model (written again).
void fill_archive(zip_t* dst, const detail::Archive* src, const std::string& xml) {
  // A copied entry that libzip cannot take is the home's damage, named; our own entries failing
  // would be a bug.
  auto fail = [&](const std::string& name, bool copied) {
    const std::string source = src ? src->source() : "";
    if (copied)
      throw HomeError(
          {source, "zip entry '" + name + "'", "corrupt zip archive (" + std::string(zip_strerror(dst)) + ")"});
    throw HomeError(
        {source, "export", "cannot add the entry '" + name + "' (" + zip_strerror(dst) + "); please report this home"});
  };
  auto add = [&](const std::string& name, zip_source_t* data, bool compress, std::time_t mtime, bool raw) {
    if (!data) fail(name, raw);
    const zip_int64_t index = zip_file_add(dst, name.c_str(), data, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(data);
      fail(name, raw);
    }
    const auto i = static_cast<zip_uint64_t>(index);
    if (!raw) zip_set_file_compression(dst, i, compress ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
    if (mtime != 0) zip_file_set_mtime(dst, i, mtime, 0);
  };
  bool xml_added = false;
  if (src) {
    for (std::size_t i = 0; i < src->entries().size(); ++i) {
      const auto& e = src->entries()[i];
      if (e.name == "Home" || e.name == "ContentDigests" || e.name == kModelEntry) continue;
      if (e.name == "Home.xml") {
        add(e.name, zip_source_buffer(dst, xml.data(), xml.size(), 0), !e.stored, e.mtime, false);
        xml_added = true;
        continue;
      }
      // start 0, length -1: the whole entry, copied without decompressing it. libzip checks a
      // stored entry's CRC as it copies it (its bytes are the data): checked first, so that a
      // damaged one is refused naming it. A deflated one goes as it is, damage and all.
      if (e.stored) src->verify(i);
      add(e.name, zip_source_zip(dst, src->handle(), i, 0, 0, -1), !e.stored, e.mtime, true);
    }
  }
  if (!xml_added) add("Home.xml", zip_source_buffer(dst, xml.data(), xml.size(), 0), true, 0, false);
  add(kModelEntry, zip_source_buffer(dst, kBoxObj, std::strlen(kBoxObj), 0), true, 0, false);
}

// Fills `dst` from the home and closes it (writing the archive); on any failure the archive is
// discarded, so nothing is left half written.
void write_archive(zip_t* dst, const detail::Archive* src, const std::string& xml, const std::string& shown) {
  try {
    fill_archive(dst, src, xml);
  } catch (...) {
    zip_discard(dst);
    throw;
  }
  if (zip_close(dst) != 0) {
    const std::string why = zip_strerror(dst);
    zip_discard(dst);
    throw HomeError({shown, "export", "the new home cannot be written (" + why + ")"});
  }
}

}  // namespace

geometry::Result<int> export_home(const std::string& home_path, const geometry::PlanFile& plan,
                                  const ImportOptions& options, const std::string& out_path) {
  try {
    const detail::OpenedHome home = detail::open_home_file(home_path);
    const std::string out = exported_xml(detail::utf8_home_xml(home.xml, home_path), home_path, plan, options);
    int code = 0;
    zip_t* dst = zip_open(out_path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
    if (!dst) throw HomeError({out_path, "(file)", "cannot be written (" + detail::zip_code_text(code) + ")"});
    write_archive(dst, home.archive ? &*home.archive : nullptr, out, out_path);
    return geometry::Result<int>::success(static_cast<int>(plan.beacons.size()));
  } catch (const HomeError& e) {
    return geometry::Result<int>::failure(e.diagnostic);
  }
}

geometry::Result<std::string> export_home_bytes(std::string_view home_bytes, const std::string& source,
                                                const geometry::PlanFile& plan, const ImportOptions& options) {
  try {
    const detail::OpenedHome home = detail::open_home_bytes(home_bytes, source);
    const std::string out = exported_xml(detail::utf8_home_xml(home.xml, source), source, plan, options);
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
    if (!buffer) throw HomeError({source, "export", zip_error_strerror(&error)});
    zip_source_keep(buffer);  // the archive's bytes are read back from it after zip_close
    std::unique_ptr<zip_source_t, decltype(&zip_source_free)> keep(buffer, &zip_source_free);
    zip_t* dst = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
    if (!dst) throw HomeError({source, "export", zip_error_strerror(&error)});
    write_archive(dst, home.archive ? &*home.archive : nullptr, out, source);
    std::string bytes;
    if (zip_source_open(buffer) != 0) throw HomeError({source, "export", "the new archive cannot be read back"});
    zip_source_seek(buffer, 0, SEEK_END);
    const zip_int64_t size = zip_source_tell(buffer);
    zip_source_seek(buffer, 0, SEEK_SET);
    bytes.resize(static_cast<std::size_t>(std::max<zip_int64_t>(size, 0)));
    const zip_int64_t got = zip_source_read(buffer, bytes.data(), bytes.size());
    zip_source_close(buffer);
    if (got != size) throw HomeError({source, "export", "the new archive cannot be read back"});
    return geometry::Result<std::string>::success(std::move(bytes));
  } catch (const HomeError& e) {
    return geometry::Result<std::string>::failure(e.diagnostic);
  }
}

}  // namespace sappo::sweethome
