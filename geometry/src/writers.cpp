// The writers of our three formats: every field spelled out, keys in a stable order,
// two-space indent.
#include "sappo/geometry/io.hpp"

#include <nlohmann/json.hpp>

#include "formats.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::geometry {
namespace {

using detail::kSystemNumbers;

// The first two keys of every document we write.
nlohmann::ordered_json document(const char* format) {
  nlohmann::ordered_json doc;
  doc["format"] = format;
  doc["version"] = 1;
  return doc;
}

nlohmann::ordered_json point_json(Vec2 p) { return nlohmann::ordered_json::array({p.x, p.y}); }

nlohmann::ordered_json ring_json(const Ring& ring) {
  auto j = nlohmann::ordered_json::array();
  for (const auto& v : ring) j.push_back(point_json(v));
  return j;
}

nlohmann::ordered_json segment_json(const Segment& s) {
  return nlohmann::ordered_json::array({point_json(s.a), point_json(s.b)});
}

}  // namespace

std::string floorplan_to_json(const FloorPlan& plan) {
  using oj = nlohmann::ordered_json;
  oj doc = document("sappo-floorplan");
  doc["name"] = plan.name;
  if (plan.north_deg) doc["north_deg"] = *plan.north_deg;
  doc["rooms"] = oj::array();
  for (const auto& r : plan.rooms) {
    oj room;
    room["id"] = r.id;
    room["name"] = r.name;
    room["polygon"] = ring_json(r.polygon);
    if (r.outdoor) room["outdoor"] = true;
    room["obstacles"] = oj::array();
    for (const auto& o : r.obstacles) {
      oj obstacle = {{"name", o.name}, {"polygon", ring_json(o.polygon)}, {"height_m", o.height_m}};
      if (o.base_m > 0.0) obstacle["base_m"] = o.base_m;
      room["obstacles"].push_back(std::move(obstacle));
    }
    room["no_mount"] = oj::array();
    for (const auto& s : r.no_mount) room["no_mount"].push_back(segment_json(s));
    doc["rooms"].push_back(std::move(room));
  }
  doc["openings"] = oj::array();
  for (const auto& o : plan.openings) {
    doc["openings"].push_back({{"id", o.id},
                               {"rooms", oj::array({o.rooms[0], o.rooms[1]})},
                               {"segment", segment_json(o.segment)},
                               {"wall_thickness_m", o.wall_thickness_m},
                               {"closed", o.closed}});
  }
  doc["outlets"] = oj::array();
  for (const auto& p : plan.outlets) doc["outlets"].push_back(point_json(p));
  if (!plan.stations.empty()) {
    doc["stations"] = oj::array();
    for (const auto& st : plan.stations) {
      doc["stations"].push_back({{"id", st.id}, {"room", st.room}, {"point", point_json(st.point)}});
    }
  }
  if (!plan.routes.empty()) {
    doc["routes"] = oj::array();
    for (const auto& r : plan.routes)
      doc["routes"].push_back({{"id", r.id}, {"room", r.room}, {"points", ring_json(r.points)}});
  }
  const SystemParams& s = plan.system;
  oj sys;
  for (const auto& f : kSystemNumbers) sys[f.name] = s.*f.member;
  sys["transducer"] = s.transducer;
  sys["ring_sides"] = s.ring_sides;
  if (s.humidity_pct) sys["humidity_pct"] = *s.humidity_pct;
  sys["hearing_model"] = std::string(to_string(s.hearing_model));
  if (s.absorption_db_per_m) sys["absorption_db_per_m"] = *s.absorption_db_per_m;
  if (s.beam_r0_m) sys["beam_r0_m"] = *s.beam_r0_m;
  doc["system"] = std::move(sys);
  return doc.dump(2) + "\n";
}

std::string beacons_to_json(const std::vector<Beacon>& beacons) {
  nlohmann::ordered_json doc = document("sappo-beacons");
  doc["beacons"] = nlohmann::ordered_json::array();
  for (const auto& b : beacons) {
    nlohmann::ordered_json j;
    j["id"] = b.id;
    j["room"] = b.room;
    j["x"] = b.x;
    j["y"] = b.y;
    j["z"] = b.z;
    j["yaw_deg"] = b.yaw_deg;
    j["arc_deg"] = b.arc_deg;
    j["tilt_deg"] = b.tilt_deg;
    j["cone_deg"] = b.cone_deg;
    j["range_m"] = b.range_m;
    j["transducer"] = b.transducer;
    j["power"] = std::string(to_string(b.power));
    if (!b.serves.empty()) j["serves"] = b.serves;
    if (b.status != BeaconStatus::none) j["status"] = std::string(to_string(b.status));
    doc["beacons"].push_back(std::move(j));
  }
  return doc.dump(2) + "\n";
}

std::string plan_to_json(const PlanFile& plan) {
  using oj = nlohmann::ordered_json;
  oj doc = document("sappo-plan");
  doc["tool_version"] = plan.tool_version;
  doc["floorplan_file"] = plan.floorplan_file;
  doc["floorplan"] = oj::parse(floorplan_to_json(plan.floorplan));
  doc["settings"] = oj::parse(plan.settings_json);
  doc["beacons"] = oj::parse(beacons_to_json(plan.beacons))["beacons"];
  doc["coverage"] = oj::parse(plan.coverage_json);
  doc["rooms"] = oj::parse(plan.rooms_json);
  doc["doorways"] = oj::parse(plan.doorways_json);
  if (!plan.house_json.empty()) doc["house"] = oj::parse(plan.house_json);
  if (!plan.house_curve_json.empty()) doc["house_curve"] = oj::parse(plan.house_curve_json);
  return doc.dump(2) + "\n";
}

}  // namespace sappo::geometry
