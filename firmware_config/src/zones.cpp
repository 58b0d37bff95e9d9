// Radio zones (docs/firmware.md §4.1): a house with more beacons than one radio id space holds
// (254) is split into zones of whole rooms, each on its own nRF24L01 channel with its own ids.
//
// A zone's table (its members) is every beacon that can take part in a fix on its floor: the
// beacons mounted in its rooms and, as guests, those of other zones that hear some of its floor
// or of the floor within kBorderMarginM of it. A guest reports its flights on its home channel
// and on each zone it is a guest of, under its id there. So wherever the robot is, the zone of
// its room alone gives it every reading the whole house would: the robot listens to one channel
// and never needs two zones' readings in one cycle.
#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include "model.hpp"
#include "model_tables.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/tables.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::firmware_config::detail {
namespace {

// The floor is sampled every kSampleM for hearing: finer than a beacon's arc or a doorway's
// edge matters to a fix, coarse enough that 600 beacons take about a second.
constexpr double kSampleM = 0.25;
// A zone's table covers this much of its neighbours' floor too: the robot switches zone on a
// fix in another zone's room, so it has crossed the border by up to a cycle's drive and a fix's
// error when it does (1 m/s for 30 ms, a few centimetres), and 0.3 m leaves ample room.
constexpr double kBorderMarginM = 0.3;
// Hearing is widened by this much (metres; radians for the angles): a beacon heard just past a
// sampled point still joins the table.
constexpr double kHearingSlackM = 0.05;

// Capacities for hearing: any house the headers accept, beacons a batch at a time (the core's
// ids are one byte, so a Deployment holds at most 254).
using HearingLimits = core::Limits<254, 255, 16384, 254, 1, 1024, 1024, 16384>;
using HearingDeployment = core::Deployment<double, HearingLimits>;

struct Box {
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  void add(double x, double y) {
    lo_x = std::min(lo_x, x);
    lo_y = std::min(lo_y, y);
    hi_x = std::max(hi_x, x);
    hi_y = std::max(hi_y, y);
  }
  double distance(double x, double y) const {
    const double dx = std::max({lo_x - x, 0.0, x - hi_x}), dy = std::max({lo_y - y, 0.0, y - hi_y});
    return std::hypot(dx, dy);
  }
};

double segment_distance(core::Vec2<double> p, core::Vec2<double> a, core::Vec2<double> b) {
  const core::Vec2<double> ab = b - a, ap = p - a;
  const double len2 = core::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(core::dot(ap, ab) / len2, 0.0, 1.0) : 0.0;
  return core::norm(ap - ab * t);
}

// Whether the segment a → b crosses the segment c → d, and where along a → b (t in [0, 1]).
bool crossing(core::Vec2<double> a, core::Vec2<double> b, core::Vec2<double> c, core::Vec2<double> d, double* t) {
  const core::Vec2<double> r = b - a, s = d - c, ca = c - a;
  const double den = r.x * s.y - r.y * s.x;
  if (std::fabs(den) < 1e-12) return false;  // parallel: the polygon's next edge decides
  const double u = (ca.x * s.y - ca.y * s.x) / den, v = (ca.x * r.y - ca.y * r.x) / den;
  if (u < 0 || u > 1 || v < 0 || v > 1) return false;
  *t = u;
  return true;
}

// A cheap necessary condition for a beacon in room `room` at `from` to hear p outside that
// room: the ray leaves the room through one of its openings (within kNearOpeningM). Only a
// ray that surely leaves through a wall is ruled out; the core's hears() decides the rest.
constexpr double kNearOpeningM = 0.02;
struct Side {
  core::Vec2<double> a, b;
};
bool may_leave_room(const HearingDeployment& d, int room, const std::vector<Side>& openings, core::Vec2<double> from,
                    core::Vec2<double> p) {
  const int count = d.room_vertex_count(room);
  const core::Vec2<double>* v = d.room_vertices(room);
  const double length = core::norm(p - from);
  if (!(length > 2 * kNearOpeningM)) return true;
  double first = 2.0;
  for (int i = 0; i < count; ++i) {
    double t = 0;
    if (crossing(from, p, v[i], v[(i + 1) % count], &t) && t * length > kNearOpeningM) first = std::min(first, t);
  }
  if (first > 1.0) return true;  // no crossing found: let hears() judge
  const core::Vec2<double> exit = from + (p - from) * first;
  for (const Side& o : openings) {
    if (segment_distance(exit, o.a, o.b) <= kNearOpeningM) return true;
  }
  return false;
}

// For each room, the plan indices of the beacons that hear some sampled point of it or of a
// neighbouring room's floor within kBorderMarginM of it; *why says what the core refused of
// the tables (then no hearing is known, and no zone can be trusted).
std::vector<std::set<std::uint16_t>> hearing_by_room(const FirmwareModel& m, core::TableError* why) {
  auto deployment = std::make_unique<HearingDeployment>();  // large: heap
  const std::size_t rooms = m.rooms.size();
  std::vector<Box> boxes(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    const auto& v = m.rooms[r].vertices_mm;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) boxes[r].add(v[i] / 1000.0, v[i + 1] / 1000.0);
  }
  // Load the floor once with the first batch to sample it.
  std::vector<std::uint16_t> batch;
  auto load = [&](std::size_t first) {
    batch.clear();
    for (std::size_t i = first; i < m.beacons.size() && batch.size() < 254; ++i) {
      batch.push_back(static_cast<std::uint16_t>(i));
    }
    return core::load_tables(ModelTables{m, &batch}, deployment.get(), why);
  };
  std::vector<std::set<std::uint16_t>> heard(rooms);
  if (m.beacons.empty() || !load(0)) return heard;  // *why says what was refused
  std::vector<std::vector<core::Vec2<double>>> own(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    const Box& b = boxes[r];
    for (double y = b.lo_y + kSampleM / 2; y < b.hi_y; y += kSampleM) {
      for (double x = b.lo_x + kSampleM / 2; x < b.hi_x; x += kSampleM) {
        if (deployment->room_at({x, y}, static_cast<int>(r)) == static_cast<int>(r)) own[r].push_back({x, y});
      }
    }
    // A room narrower than the grid still gets its vertices' mean (or a vertex) as a sample.
    if (own[r].empty()) {
      const int count = deployment->room_vertex_count(static_cast<int>(r));
      const core::Vec2<double>* v = deployment->room_vertices(static_cast<int>(r));
      core::Vec2<double> mean{0, 0};
      for (int i = 0; i < count; ++i) mean = mean + v[i] * (1.0 / count);
      own[r].push_back(deployment->room_at(mean, static_cast<int>(r)) == static_cast<int>(r) ? mean : v[0]);
    }
  }
  // Each room's points, then its neighbours' points near it.
  std::vector<std::vector<core::Vec2<double>>> points = own;
  for (std::size_t r = 0; r < rooms; ++r) {
    const int count = deployment->room_vertex_count(static_cast<int>(r));
    const core::Vec2<double>* v = deployment->room_vertices(static_cast<int>(r));
    for (auto n : m.rooms[r].neighbours) {
      for (const auto& p : own[n]) {
        if (boxes[r].distance(p.x, p.y) > kBorderMarginM) continue;
        for (int i = 0; i < count; ++i) {
          if (segment_distance(p, v[i], v[(i + 1) % count]) <= kBorderMarginM) {
            points[r].push_back(p);
            break;
          }
        }
      }
    }
  }
  // Each room's openings (either side of one lies on its boundary).
  std::vector<std::vector<Side>> room_openings(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    const int count = deployment->room_vertex_count(static_cast<int>(r));
    const core::Vec2<double>* v = deployment->room_vertices(static_cast<int>(r));
    for (const auto& o : m.openings) {
      const Side side{{o.mm[0] / 1000.0, o.mm[1] / 1000.0}, {o.mm[2] / 1000.0, o.mm[3] / 1000.0}};
      if (boxes[r].distance(side.a.x, side.a.y) > kNearOpeningM &&
          boxes[r].distance(side.b.x, side.b.y) > kNearOpeningM) {
        continue;
      }
      for (int i = 0; i < count; ++i) {
        const auto a = v[i], b = v[(i + 1) % count];
        if (segment_distance(side.a, a, b) <= kNearOpeningM || segment_distance(side.b, a, b) <= kNearOpeningM) {
          room_openings[r].push_back(side);
          break;
        }
      }
    }
  }
  for (std::size_t first = 0; first < m.beacons.size(); first += 254) {
    if (first > 0 && !load(first)) return heard;
    for (int k = 0; k < deployment->beacon_count(); ++k) {
      const auto& site = deployment->beacon(k);
      // The farthest it hears: its range, or under the beam its R0 (no margin is left beyond).
      const bool beam = deployment->hearing_model == core::HearingModel::kBeam;
      const double reach = (beam ? site.beam_r0_m : site.range_m) + kHearingSlackM;
      const auto home_room = static_cast<std::size_t>(site.room);
      for (std::size_t r = 0; r < rooms; ++r) {
        if (boxes[r].distance(site.position_m.x, site.position_m.y) > reach + kBorderMarginM) continue;
        for (const auto& p : points[r]) {
          if (deployment->room_at(p, site.room) != site.room &&
              !may_leave_room(*deployment, site.room, room_openings[home_room], site.position_m, p)) {
            continue;
          }
          if (deployment->hears(k, p, kHearingSlackM)) {
            heard[r].insert(batch[static_cast<std::size_t>(k)]);
            break;
          }
        }
      }
    }
  }
  return heard;
}

struct Centre {
  double x, y;
};

using Assigned = geometry::Result<bool>;

// One zone: the house's channel, ids in plan order (what the headers always were).
void one_zone(FirmwareModel* model) {
  FirmwareModel& m = *model;
  ZoneModel z;
  z.channel = m.radio.nrf_channel;
  for (std::size_t r = 0; r < m.rooms.size(); ++r) z.rooms.push_back(static_cast<std::uint8_t>(r));
  for (std::size_t i = 0; i < m.beacons.size(); ++i) {
    z.members.push_back(static_cast<std::uint16_t>(i));
    m.beacons[i].id = static_cast<std::uint8_t>(i + 1);
    m.beacons[i].zone = 0;
  }
  z.home = z.members.size();
  m.zones.push_back(std::move(z));
}

// What a zone's table must hold for each room: its own beacons and those that hear it; and
// where the rooms are, for growing zones.
struct RoomNeeds {
  std::vector<std::set<std::uint16_t>> need;
  std::vector<Centre> centre;
};

// Fails when a room alone needs more ids than a zone has: its beacons share one zone's ids.
geometry::Result<RoomNeeds> room_needs(const FirmwareModel& m, std::size_t cap, const std::string& file) {
  using Needs = geometry::Result<RoomNeeds>;
  const std::size_t rooms = m.rooms.size();
  core::TableError refused;
  std::vector<std::set<std::uint16_t>> need = hearing_by_room(m, &refused);
  if (refused.why) {
    const std::string rule = "the house is too large to work out which beacons hear which rooms for radio zones: ";
    return Needs::failure({file, "floorplan", rule + refused.why});
  }
  std::vector<std::vector<std::uint16_t>> mounted(rooms);
  for (std::size_t i = 0; i < m.beacons.size(); ++i) {
    mounted[m.beacons[i].room].push_back(static_cast<std::uint16_t>(i));
    need[m.beacons[i].room].insert(static_cast<std::uint16_t>(i));
  }
  std::vector<Centre> centre(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    const auto& v = m.rooms[r].vertices_mm;
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) sx += v[i], sy += v[i + 1];
    const double n = static_cast<double>(v.size() / 2);
    centre[r] = {sx / n / 1000.0, sy / n / 1000.0};
    if (mounted[r].size() > cap) {
      // A room is never split between zones: its beacons share its zone's id space.
      return Needs::failure({file, "beacons[" + std::to_string(mounted[r][cap]) + "]",
                             "beacon " + std::to_string(cap + 1) + " of " + std::to_string(mounted[r].size()) +
                                 ": radio ids are one byte (0 is the robot, 255 a broadcast), so a radio zone "
                                 "holds at most " +
                                 std::to_string(cap) + " beacons, and all of these are in room '" + m.rooms[r].id +
                                 "', which is never split between zones"});
    }
    if (need[r].size() > cap) {
      return Needs::failure({file, "floorplan.rooms[" + std::to_string(r) + "]",
                             "room '" + m.rooms[r].id + "' needs " + std::to_string(need[r].size()) + " beacons (" +
                                 std::to_string(mounted[r].size()) +
                                 " mounted in it, the others hear it), more than the " + std::to_string(cap) +
                                 " radio ids of a zone (ids are one byte: 0 is the robot, 255 a broadcast)"});
    }
  }
  return Needs::success({std::move(need), std::move(centre)});
}

// The lowest, leftmost room not yet in a zone: where the next zone starts.
std::size_t lowest_room(const std::vector<Centre>& centre, const std::vector<bool>& taken) {
  const std::size_t rooms = centre.size();
  std::size_t seed = rooms;
  for (std::size_t r = 0; r < rooms; ++r) {
    if (taken[r]) continue;
    if (seed == rooms || centre[r].y < centre[seed].y - 1e-9 ||
        (std::fabs(centre[r].y - centre[seed].y) <= 1e-9 && centre[r].x < centre[seed].x)) {
      seed = r;
    }
  }
  return seed;
}

// A zone's rooms (sorted) and its table, the beacons they need.
struct ZoneDraft {
  std::vector<std::uint8_t> rooms;
  std::set<std::uint16_t> table;
};

// Grows a zone from `seed`: it takes the room nearest the seed among those an open opening leads
// to (else the nearest of all) while its table stays within the cap, so that zones come out
// compact, bordering few others. Marks its rooms taken.
ZoneDraft grow_zone(const FirmwareModel& m, const RoomNeeds& needs, std::size_t cap, std::size_t seed,
                    std::vector<bool>* taken_rooms) {
  const std::size_t rooms = m.rooms.size();
  const auto& need = needs.need;
  const auto& centre = needs.centre;
  std::vector<bool>& taken = *taken_rooms;
  std::vector<std::uint8_t> zone_rooms{static_cast<std::uint8_t>(seed)};
  std::set<std::uint16_t> table = need[seed];
  std::vector<bool> linked(rooms, false);  // reached through an open opening from the zone
  taken[seed] = true;
  for (auto n : m.rooms[seed].neighbours) linked[n] = true;
  for (;;) {
    std::vector<std::size_t> order;
    for (std::size_t r = 0; r < rooms; ++r) {
      if (!taken[r]) order.push_back(r);
    }
    auto dist = [&](std::size_t r) { return std::hypot(centre[r].x - centre[seed].x, centre[r].y - centre[seed].y); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (linked[a] != linked[b]) return static_cast<bool>(linked[a]);
      return dist(a) < dist(b);
    });
    bool grew = false;
    for (std::size_t r : order) {
      std::size_t extra = 0;
      for (auto b : need[r]) extra += table.count(b) ? 0 : 1;
      if (table.size() + extra > cap) continue;
      table.insert(need[r].begin(), need[r].end());
      zone_rooms.push_back(static_cast<std::uint8_t>(r));
      taken[r] = true;
      for (auto n : m.rooms[r].neighbours) linked[n] = true;
      grew = true;
      break;
    }
    if (!grew) break;
  }
  std::sort(zone_rooms.begin(), zone_rooms.end());
  return {std::move(zone_rooms), std::move(table)};
}

// The zone of a draft: its members, those mounted in its rooms first (in plan order), then the
// guests; and its rooms' bounding box.
ZoneModel make_zone(const FirmwareModel& m, ZoneDraft draft) {
  const std::size_t rooms = m.rooms.size();
  const std::vector<std::uint8_t>& zone_rooms = draft.rooms;
  const std::set<std::uint16_t>& table = draft.table;
  ZoneModel z;
  z.rooms = zone_rooms;
  for (std::uint16_t b : table) {
    if (m.beacons[b].room < rooms &&
        std::find(zone_rooms.begin(), zone_rooms.end(), m.beacons[b].room) != zone_rooms.end()) {
      z.members.push_back(b);
    }
  }
  z.home = z.members.size();
  for (std::uint16_t b : table) {
    if (std::find(z.members.begin(), z.members.end(), b) == z.members.end()) z.members.push_back(b);
  }
  Box box;
  for (auto r : zone_rooms) {
    const auto& v = m.rooms[r].vertices_mm;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) box.add(v[i], v[i + 1]);
  }
  z.box_mm[0] = static_cast<std::int32_t>(box.lo_x);
  z.box_mm[1] = static_cast<std::int32_t>(box.lo_y);
  z.box_mm[2] = static_cast<std::int32_t>(box.hi_x);
  z.box_mm[3] = static_cast<std::int32_t>(box.hi_y);
  return z;
}

// Rooms grouped greedily into zones, from the lowest, leftmost room left on.
void group_rooms(FirmwareModel* model, const RoomNeeds& needs, std::size_t cap) {
  FirmwareModel& m = *model;
  std::vector<bool> taken(m.rooms.size(), false);
  std::size_t left = m.rooms.size();
  while (left > 0) {
    ZoneDraft draft = grow_zone(m, needs, cap, lowest_room(needs.centre, taken), &taken);
    left -= draft.rooms.size();
    const auto zone = static_cast<std::uint8_t>(m.zones.size());
    for (auto r : draft.rooms) m.room_zone[r] = zone;
    m.zones.push_back(make_zone(m, std::move(draft)));
  }
}

// Ids: member k of a zone has id k + 1 there.
void assign_ids(FirmwareModel* model) {
  FirmwareModel& m = *model;
  for (auto& b : m.beacons) b.guest_of.clear();
  for (std::size_t z = 0; z < m.zones.size(); ++z) {
    const ZoneModel& zone = m.zones[z];
    for (std::size_t k = 0; k < zone.members.size(); ++k) {
      BeaconModel& b = m.beacons[zone.members[k]];
      if (k < zone.home) {
        b.zone = static_cast<std::uint8_t>(z);
        b.id = static_cast<std::uint8_t>(k + 1);
      } else {
        b.guest_of.emplace_back(static_cast<std::uint8_t>(z), static_cast<std::uint8_t>(k + 1));
      }
    }
  }
}

// Two zones border each other when one's table holds the other's beacon, or an open opening
// joins their rooms: they must not share a channel, or the robot would take a beacon of one
// for the other's beacon of the same id. Zones apart share channels safely: no beacon of
// one hears any floor of the other (it would be a guest there, and the zones would border).
std::vector<std::set<std::size_t>> zone_borders(const FirmwareModel& m) {
  const std::size_t zones = m.zones.size();
  std::vector<std::set<std::size_t>> borders(zones);
  for (std::size_t z = 0; z < zones; ++z) {
    for (std::size_t k = m.zones[z].home; k < m.zones[z].members.size(); ++k) {
      const std::size_t other = m.beacons[m.zones[z].members[k]].zone;
      borders[z].insert(other);
      borders[other].insert(z);
    }
    for (auto r : m.zones[z].rooms) {
      for (auto n : m.rooms[r].neighbours) {
        if (m.room_zone[n] != z) {
          borders[z].insert(m.room_zone[n]);
          borders[m.room_zone[n]].insert(z);
        }
      }
    }
  }
  return borders;
}

// Channels: the house's own first (--channel or the derived one), then the other derived
// channels from it on, then 82 and 83, the last inside the ISM band.
std::vector<int> channel_order(const RadioPlan& radio) {
  std::vector<int> channels{radio.nrf_channel};
  const int span = kLastDerivedChannel - kFirstDerivedChannel + 1;
  const int start = std::clamp(radio.nrf_channel, kFirstDerivedChannel, kLastDerivedChannel) - kFirstDerivedChannel;
  for (int i = 0; i < span; ++i) {
    const int ch = kFirstDerivedChannel + (start + i) % span;
    if (ch != radio.nrf_channel) channels.push_back(ch);
  }
  for (int ch : {82, 83}) {
    if (ch != radio.nrf_channel) channels.push_back(ch);
  }
  return channels;
}

// Each zone the first channel in channel_order() that no zone it borders took before it.
Assigned assign_channels(FirmwareModel* model, const std::string& file) {
  FirmwareModel& m = *model;
  const std::size_t zones = m.zones.size();
  const std::vector<std::set<std::size_t>> borders = zone_borders(m);
  const std::vector<int> channels = channel_order(m.radio);
  for (std::size_t z = 0; z < zones; ++z) {
    std::set<int> used;
    for (std::size_t other : borders[z]) {
      if (other < z) used.insert(m.zones[other].channel);
    }
    auto free = std::find_if(channels.begin(), channels.end(), [&](int ch) { return used.count(ch) == 0; });
    if (free == channels.end()) {
      return Assigned::failure({file, "floorplan.rooms[" + std::to_string(m.zones[z].rooms.front()) + "]",
                                "radio zone " + std::to_string(z) + " borders zones on all " +
                                    std::to_string(channels.size()) +
                                    " channels it may use (74..83): allow more beacons per zone "
                                    "(sappo firmware --zone-beacons) so that fewer zones meet"});
    }
    m.zones[z].channel = *free;
  }
  return Assigned::success(true);
}

}  // namespace

Assigned assign_zones(FirmwareModel* model, const FirmwareOptions& options, const std::string& file) {
  FirmwareModel& m = *model;
  const auto cap = static_cast<std::size_t>(options.zone_max_beacons);
  m.zones.clear();
  m.room_zone.assign(m.rooms.size(), 0);
  if (m.beacons.size() <= cap) {
    one_zone(&m);
    return Assigned::success(true);
  }
  geometry::Result<RoomNeeds> needs = room_needs(m, cap, file);
  if (!needs.ok()) return Assigned::failure(*needs.error);
  group_rooms(&m, *needs.value, cap);
  if (m.zones.size() > 255) {
    return Assigned::failure(
        {file, "beacons",
         "the house needs " + std::to_string(m.zones.size()) + " radio zones; the headers number at most 255"});
  }
  assign_ids(&m);
  return assign_channels(&m, file);
}

}  // namespace sappo::firmware_config::detail
