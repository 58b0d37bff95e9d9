// The importer's entry points: read the home, choose the level, map it (rooms, doors and
// windows, furniture), then pass the result through the floor plan reader, so that an imported
// floor plan obeys every rule a hand-written one does.
#include <algorithm>
#include <cmath>

#include "archive.hpp"
#include "mapping.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::sweethome {
namespace {

using detail::HomeError;

geometry::Result<ImportedHome> map_home(const detail::Home& home, const ImportOptions& options) {
  detail::Context ctx{home};
  for (const auto& l : home.levels) ctx.summary.levels.push_back("'" + l.name + "' (id " + l.id + ")");
  ctx.level = detail::choose_level(home, options);
  if (ctx.level) ctx.summary.level = ctx.level->name;
  ctx.plan.name = !home.name.empty() ? home.name : home.source;
  if (ctx.level && home.levels.size() > 1) ctx.plan.name += " - " + ctx.level->name;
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
    d.path = ctx.level ? "level '" + ctx.level->name + "'" : "home";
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
  std::string s = "imported";
  if (!level.empty()) s += " level '" + level + "' (of " + std::to_string(levels.size()) + ")";
  s += ": " + count(rooms, "room", "rooms") + (rooms_from_walls ? " found between the walls" : "");
  if (!outdoor_rooms.empty()) {
    s += " (" + std::to_string(outdoor_rooms.size()) + " outdoor, planned only with --include-outdoor:";
    for (std::size_t i = 0; i < outdoor_rooms.size(); ++i) s += (i ? ", " : " ") + outdoor_rooms[i];
    s += ")";
  }
  s += ", " + count(openings, "door", "doors") + " between rooms, " + count(doors_outside, "door", "doors") +
       " to the outside and " + count(windows, "window", "windows") + " (no_mount), " +
       count(obstacles, "obstacle", "obstacles") + ", " + count(outlets, "outlet", "outlets");
  if (beacons > 0) s += ", " + count(beacons, "sappo beacon", "sappo beacons");
  s += "\n";
  if (!left_out.empty()) {
    s += "left out (" + std::to_string(left_out.size()) + "):\n";
    for (const auto& l : left_out) s += "  " + l + "\n";
  }
  return s;
}

std::string beacon_piece_name(const std::string& beacon_id) { return beacon_id + std::string(kBeaconSuffix); }

bool is_home_file(const std::string& path) {
  auto ends = [&](const char* tail) {
    const std::string p = detail::lower(path), t = tail;
    return p.size() >= t.size() && p.compare(p.size() - t.size(), t.size(), t) == 0;
  };
  if (ends(".sh3d") || ends(".sh3x")) return true;
  if (ends(".json")) return false;
  // Any other name: by content (a zip, or XML whose root element is <home>).
  auto text = geometry::read_text_file(path);
  if (!text) return ends(".xml");
  if (detail::is_zip(*text)) return true;
  const std::size_t head = std::min<std::size_t>(text->size(), 4096);
  std::string_view start(text->data(), head);
  for (std::size_t at = start.find('<'); at != std::string_view::npos; at = start.find('<', at + 1)) {
    if (at + 1 < start.size() && (start[at + 1] == '?' || start[at + 1] == '!')) continue;
    return start.substr(at + 1, 4) == "home";
  }
  return false;
}

geometry::Result<ImportedHome> import_home_xml(std::string_view xml, const std::string& source,
                                               const ImportOptions& options) {
  try {
    return map_home(detail::parse_home_xml(xml, source), options);
  } catch (const HomeError& e) {
    return geometry::Result<ImportedHome>::failure(e.diagnostic);
  }
}

geometry::Result<ImportedHome> import_home(const std::string& path, const ImportOptions& options) {
  try {
    return import_home_xml(detail::read_home_xml(path), path, options);
  } catch (const HomeError& e) {
    return geometry::Result<ImportedHome>::failure(e.diagnostic);
  }
}

}  // namespace sappo::sweethome
