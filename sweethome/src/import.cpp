// The importer's entry points: read the home, choose the level, map it (rooms, doors and
// windows, furniture), then pass the result through the floor plan reader, so that an imported
// floor plan obeys every rule a hand-written one does.
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "archive.hpp"
#include "mapping.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::sweethome {
namespace {

using detail::HomeError;

// `name` within the floor plan's name rules: control characters and invalid UTF-8 (a file
// name) shown as escapes, then cut to 200 bytes at a character boundary.
std::string fitted_name(const std::string& name) {
  const std::string s = geometry::name_problem(name).empty() ? name : geometry::printable(name);
  return std::string(detail::utf8_prefix(s, geometry::limits::kMaxNameBytes));
}

// A printed name: control characters escaped, cut to a few dozen bytes.
std::string show(const std::string& name) { return geometry::printable(detail::shown(name)); }

geometry::Result<ImportedHome> map_home(const detail::Home& home, const ImportOptions& options) {
  detail::Context ctx{home};
  for (const auto& l : home.levels)
    ctx.summary.levels.push_back("'" + detail::shown(l.name) + "' (id " + detail::shown(l.id) + ")");
  ctx.level = detail::choose_level(home, options);
  if (ctx.level) ctx.summary.level = ctx.level->name;
  // The plan's name is made here, from names each within the rules; joined, it may grow past
  // the floor plan's 200 bytes, and is then cut (at a character) rather than refused.
  std::string name = !home.name.empty() ? home.name : home.source;
  if (ctx.level && home.levels.size() > 1) name += " - " + ctx.level->name;
  ctx.plan.name = fitted_name(name);
  if (home.north_direction) {
    // The compass turns north clockwise on Sweet Home 3D's screen (y down) by northDirection
    // from straight up; with y flipped to point north-up, that is 90° - northDirection
    // counter-clockwise from +x.
    double north = std::fmod(90.0 - geometry::rad_to_deg(*home.north_direction), 360.0);
    if (north < 0) north += 360.0;
    north = std::round(north * 1e4) / 1e4;
    ctx.plan.north_deg = north >= 360.0 ? 0.0 : north;
  }
  // Rooms are as high as their level (or the home's walls) unless that is too low for a beacon.
  const double ceiling = (ctx.level ? ctx.level->height : home.wall_height) / 100.0;
  if (ceiling >= ctx.plan.system.beacon_height_m && ceiling <= 20.0) ctx.plan.system.ceiling_height_m = ceiling;
  detail::map_rooms(ctx);
  detail::map_doors_and_windows(ctx);
  detail::map_furniture(ctx);
  ctx.summary.rooms = static_cast<int>(ctx.plan.rooms.size());

  // Through the reader: the floor plan the user gets is exactly what its JSON would give.
  const std::string json = geometry::floorplan_to_json(ctx.plan);
  auto checked = geometry::parse_floorplan(json, home.source);
  if (!checked.ok()) {
    geometry::Diagnostic d = *checked.error;
    d.message = "the imported floor plan breaks a rule (" + d.path + ": " + d.message + "); please report this home";
    d.path = ctx.level ? "level '" + detail::shown(ctx.level->name) + "'" : "home";
    return geometry::Result<ImportedHome>::failure(d);
  }
  ImportedHome out;
  out.plan = std::move(*checked.value);
  out.plan.source = home.source;
  for (auto& b : ctx.beacons) b.power = geometry::power_for(out.plan, b.position());
  out.beacons = std::move(ctx.beacons);
  out.summary = std::move(ctx.summary);
  return geometry::Result<ImportedHome>::success(std::move(out));
}

}  // namespace

std::string ImportSummary::text() const {
  auto count = [](int n, const std::string& one, const std::string& many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  // Every name from the home is shown escaped and cut: a level called "\e]0;…\a" must not
  // retitle the terminal, nor a 1 MB name fill it.
  std::string s = "imported";
  if (!level.empty()) s += " level '" + show(level) + "' (of " + std::to_string(levels.size()) + ")";
  s += ": " + count(rooms, "room", "rooms") + (rooms_from_walls ? " found between the walls" : "");
  if (!outdoor_rooms.empty()) {
    s += " (" + std::to_string(outdoor_rooms.size()) + " outdoor, planned only with --include-outdoor:";
    const std::size_t shown_rooms = std::min<std::size_t>(outdoor_rooms.size(), limits::kMaxLeftOutLines);
    for (std::size_t i = 0; i < shown_rooms; ++i) s += (i ? ", " : " ") + show(outdoor_rooms[i]);
    if (shown_rooms < outdoor_rooms.size()) s += " and " + std::to_string(outdoor_rooms.size() - shown_rooms) + " more";
    s += ")";
  }
  s += ", " + count(openings, "door", "doors") + " between rooms, " + count(doors_outside, "door", "doors") +
       " to the outside and " + count(windows, "window", "windows") + " (no_mount), " +
       count(obstacles, "obstacle", "obstacles") + ", " + count(outlets, "outlet", "outlets");
  if (beacons > 0) s += ", " + count(beacons, "sappo beacon", "sappo beacons");
  s += "\n";
  if (!left_out.empty()) {
    s += "left out (" + std::to_string(left_out.size()) + "):\n";
    const std::size_t lines = std::min<std::size_t>(left_out.size(), limits::kMaxLeftOutLines);
    for (std::size_t i = 0; i < lines; ++i) s += "  " + geometry::printable(left_out[i]) + "\n";
    if (lines < left_out.size()) s += "  ... and " + std::to_string(left_out.size() - lines) + " more\n";
  }
  return s;
}

std::string beacon_piece_name(const std::string& beacon_id) { return beacon_id + std::string(kBeaconSuffix); }

namespace {

bool named_as_home(const std::string& path) {
  const std::string p = detail::lower(path);
  for (const std::string tail : {".sh3d", ".sh3x", ".xml"}) {
    if (p.size() >= tail.size() && p.compare(p.size() - tail.size(), tail.size(), tail) == 0) return true;
  }
  return false;
}

// What the first bytes say: a zip, JSON ({ or [ after a UTF-8 BOM and whitespace), or perhaps
// XML (a <, or the zero bytes of UTF-16 and UTF-32 text).
enum class Looks { zip, json, xml, other };
Looks looks(std::string_view head) {
  if (detail::is_zip(head)) return Looks::zip;
  std::string_view rest = head;
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
  while (!rest.empty() && (rest[0] == ' ' || rest[0] == '\t' || rest[0] == '\n' || rest[0] == '\r'))
    rest.remove_prefix(1);
  if (!rest.empty() && (rest[0] == '{' || rest[0] == '[')) return Looks::json;
  if (!rest.empty() && rest[0] == '<') return Looks::xml;
  if (head.find('\0') != std::string_view::npos && head.find('<') != std::string_view::npos) return Looks::xml;
  if (head.substr(0, 2) == "\xFF\xFE" || head.substr(0, 2) == "\xFE\xFF") return Looks::xml;
  return Looks::other;
}

}  // namespace

bool is_home_file(const std::string& path) {
  std::string head;
  try {
    head = detail::read_head(path, 4096);
  } catch (const HomeError&) {
    return named_as_home(path);  // unreadable: the reader the name points to says why
  }
  switch (looks(head)) {
    case Looks::zip:
      return true;
    case Looks::json:
      return false;
    case Looks::other:
      return named_as_home(path);
    case Looks::xml:
      break;
  }
  // XML: its root element decides, however long the prolog and whatever the encoding.
  try {
    const std::string xml = detail::utf8_home_xml(detail::read_xml_file(path), path);
    pugi::xml_document doc;
    doc.load_buffer(xml.data(), xml.size(), pugi::parse_minimal, pugi::encoding_utf8);  // a partial tree is enough
    const pugi::xml_node root = doc.document_element();
    if (root) return std::string_view(root.name()) == "home";
  } catch (const HomeError&) {
  }
  return named_as_home(path);
}

geometry::Result<ImportedHome> import_home_xml(std::string_view xml, const std::string& source,
                                               const ImportOptions& options) {
  try {
    return map_home(detail::parse_home_xml(xml, source), options);
  } catch (const HomeError& e) {
    return geometry::Result<ImportedHome>::failure(e.diagnostic);
  }
}

geometry::Result<ImportedHome> import_home_bytes(std::string_view bytes, const std::string& source,
                                                 const ImportOptions& options) {
  try {
    return import_home_xml(detail::open_home_bytes(bytes, source).xml, source, options);
  } catch (const HomeError& e) {
    return geometry::Result<ImportedHome>::failure(e.diagnostic);
  }
}

geometry::Result<ImportedHome> import_home(const std::string& path, const ImportOptions& options) {
  try {
    return import_home_xml(detail::open_home_file(path).xml, path, options);
  } catch (const HomeError& e) {
    return geometry::Result<ImportedHome>::failure(e.diagnostic);
  }
}

}  // namespace sappo::sweethome
