// The top view: an orthographic plan at px_per_m, legend on the right, scale bar below.
#include <algorithm>
#include <cmath>
#include <tuple>
#include <cstdio>

#include "sappo/coverage/hearing.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/walls.hpp"
#include "sappo/geometry/text.hpp"
#include "label_layout.hpp"
#include "views.hpp"

namespace sappo::render {
namespace {

using detail::box_gap;
using detail::boxes_overlap;
using geometry::Box;
using geometry::kPi;
using geometry::Ring;

constexpr int kPad = 16;
constexpr int kTitlePx = 18, kSubtitlePx = 12, kRoomPx = 13, kRoomNotePx = 11, kBeaconPx = 11;
constexpr double kSymbolPx = 14.0;  // beacon wedge radius: a symbol, the same at every scale
constexpr double kRoutePx = 2.0;    // a circulation route's line

// A world direction (radians, counter-clockwise) in pixel space, where y points down.
Vec2 pixel_direction(double theta) { return {std::cos(theta), -std::sin(theta)}; }

std::string percent(double fraction) { return geometry::percent(fraction, 0); }

Ring mapped(const Ring& ring, const ToPixels& to) {
  Ring out;
  out.reserve(ring.size());
  for (const Vec2 p : ring) out.push_back(to(p));
  return out;
}

bool left_out(const coverage::CoverageReport& report, const geometry::Room& room) {
  return std::find(report.left_out.begin(), report.left_out.end(), room.id) != report.left_out.end();
}

// Centre for a w × h label inside the room: clear of walls, obstacles and `blockers`, and
// among equally clear places the one nearest the room's centroid; nothing when it fits nowhere.
std::optional<Vec2> place_label(const Ring& room, const std::vector<Ring>& obstacles, const std::vector<Box>& blockers,
                                double w, double h, double step) {
  const Box bounds = geometry::bounds_of(room);
  const Vec2 centroid = ring_centroid(room);
  std::optional<Vec2> best;
  double best_score = -1e300;
  constexpr double kEnough = 28.0;  // clearance beyond which the place no longer matters
  for (double cy = bounds.min.y + h / 2; cy <= bounds.max.y - h / 2; cy += step) {
    for (double cx = bounds.min.x + w / 2; cx <= bounds.max.x - w / 2; cx += step) {
      // Whole pixels, as the label will be drawn.
      const Vec2 corner{std::round(cx - w / 2), std::round(cy - h / 2)};
      const Box box{corner, {corner.x + w, corner.y + h}};
      bool fits = true;
      for (const Vec2 v : room) {
        fits = fits && !(v.x > box.min.x && v.x < box.max.x && v.y > box.min.y && v.y < box.max.y);
      }
      for (const Box& b : blockers) fits = fits && !boxes_overlap(box, b);
      for (const Ring& o : obstacles) {
        fits = fits && !boxes_overlap(box, geometry::bounds_of(o));
      }
      if (!fits) continue;
      double clearance = kEnough;
      for (int i = 0; i < 9 && fits; ++i) {
        const Vec2 s{box.min.x + w * (i % 3) / 2.0, box.min.y + h * (i / 3) / 2.0};
        if (!geometry::point_in_ring(room, s)) {
          fits = false;
          break;
        }
        clearance = std::min(clearance, geometry::distance_to_ring_boundary(room, s));
        for (const Ring& o : obstacles) {
          clearance = std::min(clearance, geometry::distance_to_ring_boundary(o, s));
        }
      }
      if (!fits) continue;
      for (const Box& b : blockers) clearance = std::min(clearance, box_gap(box, b));
      const double score = clearance - 0.01 * geometry::distance({cx, cy}, centroid);
      if (score > best_score) {
        best_score = score;
        best = corner + Vec2{w / 2, h / 2};
      }
    }
  }
  return best;
}

struct Layout {
  ToPixels to;
  int map_x = 0, map_y = 0, map_w = 0, map_h = 0;
  int legend_x = 0;
  int width = 0, height = 0;
};

// The map's title unless an overlay gives its own: the option's, else the plan's name (and the
// room's) and what the layer shows.
std::string top_title(const MapInputs& in, const MapOptions& o) {
  if (!o.title.empty()) return o.title;
  const auto& plan = in.scene.plan();
  std::string title = plan.name.empty() ? std::string("Floor plan") : plan.name;
  if (o.room) {
    const auto& room = plan.rooms[*o.room];
    title += ", " + (room.name.empty() ? room.id : room.name);
  }
  return title + ": " + layer_caption(o.layer);
}

// The subtitle unless an overlay gives its own: the beacons and the share of the floor the
// robot can reach that is localizable, in the house or in the room.
std::string top_subtitle(const MapInputs& in, const MapOptions& o) {
  const auto& plan = in.scene.plan();
  double fraction = in.report.house.localizable_fraction;
  double loc = in.report.house.localizable_m2, nav = in.report.house.navigable_m2;
  std::size_t beacons = in.beacons.size();
  if (o.room) {
    const auto& rc = in.report.rooms[*o.room];
    fraction = rc.localizable_fraction;
    loc = rc.localizable_m2;
    nav = rc.navigable_m2;
    beacons = static_cast<std::size_t>(std::count_if(in.beacons.begin(), in.beacons.end(),
                                                     [&](const auto& b) { return b.room == plan.rooms[*o.room].id; }));
  }
  // The house's share by the one rule of SPEC §18: outdoor rooms without beacons left out.
  const bool rooms_left_out = !o.room && !in.report.left_out.empty();
  return std::to_string(beacons) + (beacons == 1 ? " beacon" : " beacons") + (o.room ? " in the room" : "") +
         ". The robot is localizable on " + percent(fraction) + " of the floor it can reach (" +
         geometry::fixed(loc, 1) + " of " + geometry::fixed(nav, 1) + " m\u00b2" +
         (rooms_left_out ? ", outdoor rooms without beacons left out" : "") + ").";
}

LegendSpec top_legend_spec(const MapInputs& in, const MapOptions& o, const TopOverlay* overlay) {
  const auto& system = in.scene.system();
  LegendSpec spec;
  spec.layer = o.layer;
  spec.hdop_max = system.hdop_max;
  spec.sigma_mm = coverage::range_sigma_m(system) * 1000.0;
  spec.ceiling_m = system.ceiling_height_m;
  if (overlay) {
    spec.floor_fade = overlay->floor_fade;
    spec.head = overlay->legend_head;
  }
  // The legend gives a beacon's arc and blind radius when all beacons share them, and no
  // blind zone when none has one.
  spec.routes = !o.routes.empty();
  spec.blind_zones = std::any_of(in.beacons.begin(), in.beacons.end(),
                                 [&](const auto& b) { return coverage::blind_radius(b, system) > 0.0; });
  for (const auto& b : in.beacons) {
    const double r = coverage::blind_radius(b, system);
    const double r0 = coverage::blind_radius(in.beacons.front(), system);
    if (std::fabs(r - r0) > 0.005)
      spec.blind_radius_m = 0.0;
    else if (spec.blind_radius_m > 0.0)
      spec.blind_radius_m = r0;
    if (b.arc_deg != in.beacons.front().arc_deg)
      spec.arc_deg = 0.0;
    else if (spec.arc_deg > 0.0)
      spec.arc_deg = b.arc_deg;
  }
  return spec;
}

// The map of `world` at s px/m below the titles, with a margin round it (whole pixels, so
// that the origin is one); the legend right of it, `legend_h` tall; the scale bar below.
Layout top_layout(const Fonts& fonts, const Box& world, double s, const std::string& title, const std::string& subtitle,
                  int legend_h) {
  Layout L;
  const double margin = std::round(std::max(24.0, 0.5 * s));
  const int title_h = kPad + fonts.height(kTitlePx, true) + 2 + fonts.height(kSubtitlePx, false) + 12;
  L.map_x = kPad;
  L.map_y = title_h;
  L.to.s = s;
  L.to.c0 = std::round(L.map_x + margin - world.min.x * s);
  L.to.r0 = std::round(L.map_y + margin + world.max.y * s);
  L.map_w = static_cast<int>(std::ceil(L.to.c0 + world.max.x * s + margin)) - L.map_x;
  L.map_h = static_cast<int>(std::ceil(L.to.r0 - world.min.y * s + margin)) - L.map_y;
  L.legend_x = L.map_x + L.map_w + 28;
  constexpr int kFooter = 40;
  const int title_w = std::max(fonts.width(title, kTitlePx, true), fonts.width(subtitle, kSubtitlePx, false));
  L.width = std::max(L.legend_x + kLegendWidth + kPad, title_w + 2 * kPad);
  L.height = std::max(L.map_y + L.map_h + kFooter, L.map_y + legend_h) + kPad;
  return L;
}

// The floor: one texel per sample of the map area, rows bottom first as the world's y; mixed
// `fade` towards white (an overlay's).
void draw_floor(Painter& p, const MapInputs& in, Layer layer, const Layout& L, int ss, double fade) {
  const ToPixels& to = L.to;
  coverage::GridSpec samples;
  samples.cell = 1.0 / (to.s * ss);
  samples.nx = L.map_w * ss;
  samples.ny = L.map_h * ss;
  samples.origin = {(L.map_x - to.c0) / to.s, (to.r0 - (L.map_y + L.map_h)) / to.s};
  const int hatch_period = static_cast<int>(std::lround(kHatchPx * ss));
  const int hatch_width = static_cast<int>(std::lround(kHatchWidthPx * ss * std::sqrt(2.0)));
  floor_texels(in, layer, samples, hatch_period, hatch_width, palette::background, in.scratch.floor);
  if (fade > 0.0) {
    for (Rgba& t : in.scratch.floor) t = faded(t, fade);
  }
  const Texture floor = p.upload(samples.nx, samples.ny, in.scratch.floor);
  p.image(floor, {static_cast<double>(L.map_x), static_cast<double>(L.map_y + L.map_h)},
          {static_cast<double>(L.map_x + L.map_w), static_cast<double>(L.map_y)});
}

// Obstacles, shaded by height.
void draw_obstacles(Painter& p, const geometry::FloorPlan& plan, const ToPixels& to, double ceiling) {
  for (const auto& room : plan.rooms) {
    for (const auto& obstacle : room.obstacles) {
      const Ring ring = mapped(obstacle.polygon, to);
      const Rgba c = palette::obstacle(obstacle.height_m, ceiling);
      p.fill({ring}, c);
      p.stroke(ring, 1.0, palette::shaded(c, 0.7), true);
    }
  }
}

// A room's map shows its neighbours faded: the crop is the room's box, not the room. Walls,
// doors and beacons stay sharp over the veil.
void draw_veil(Painter& p, const Layout& L, const Ring& room_polygon) {
  const double x0 = L.map_x, y0 = L.map_y, x1 = L.map_x + L.map_w, y1 = L.map_y + L.map_h;
  Ring room = mapped(room_polygon, L.to);
  std::reverse(room.begin(), room.end());
  p.fill({{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}, room}, Rgba{255, 255, 255, 150});
}

// An opening over its wall: a closed door as a block (or a thick line in a wall of no
// thickness), a door as its leaf and swing, a wider passage as its two thresholds.
void draw_opening(Painter& p, const geometry::Opening& opening, const geometry::Room& room, const ToPixels& to,
                  double wall_px) {
  const geometry::Segment seg = opening.segment;
  const geometry::Segment far = geometry::opening_far_side(opening, room);
  const double width = seg.length();
  if (width <= 0.0) return;
  const Vec2 u = (1.0 / width) * (seg.b - seg.a);
  Vec2 n{-u.y, u.x};
  if (!geometry::point_in_ring(room.polygon, 0.5 * (seg.a + seg.b) + 0.02 * n)) n = -1.0 * n;
  if (opening.closed) {
    if (opening.wall_thickness_m > 0.0) {
      p.fill({mapped({seg.a, seg.b, far.b, far.a}, to)}, palette::closed_door);
    } else {
      p.stroke(std::vector<Vec2>{to(seg.a), to(seg.b)}, wall_px + 1.5, palette::closed_door);
    }
  } else if (width <= 1.2) {
    // A door leaf swung open into the first room, hinged at one jamb, and its swing.
    const Vec2 leaf_end = seg.a + width * n;
    p.stroke(std::vector<Vec2>{to(seg.a), to(leaf_end)}, 1.3, palette::door_mark);
    const double start = std::atan2(u.y, u.x);
    double sweep = std::atan2(n.y, n.x) - start;
    while (sweep > kPi) sweep -= 2 * kPi;
    while (sweep <= -kPi) sweep += 2 * kPi;
    auto arc = arc_points(seg.a, width, start, sweep, 0.02);
    for (auto& q : arc) q = to(q);
    p.stroke(arc, 1.0, palette::door_mark);
  } else {
    // A wide passage (an arch): its thresholds, dashed.
    for (const auto& line : {seg, far}) {
      const std::vector<Vec2> pts{to(line.a), to(line.b)};
      for (const auto& d : dashes(pts, 5.0, 4.0)) p.stroke(d, 1.0, palette::door_mark);
    }
  }
}

// Walls, then the doors over them.
void draw_walls(Painter& p, const coverage::Scene& scene, const ToPixels& to) {
  const auto& plan = scene.plan();
  const double wall_px = std::max(2.5, 0.05 * to.s);
  for (const auto& wall : scene.walls()) {
    p.stroke(std::vector<Vec2>{to(wall.a), to(wall.b)}, wall_px, palette::wall);
  }
  for (const auto& opening : plan.openings) {
    const int ri = plan.room_index(opening.rooms[0]);
    if (ri < 0) continue;
    draw_opening(p, opening, plan.rooms[static_cast<std::size_t>(ri)], to, wall_px);
  }
}

// Beacons: blind zone (dashed), then the wedge of the arc. Returns each beacon's mark, the box
// of its wedge, in order; those on the labels' area are taken in `layout`, kept clear of
// every label.
std::vector<Box> draw_beacons(Painter& p, const MapInputs& in, const ToPixels& to, const Box& label_area,
                              detail::LabelLayout& layout) {
  const auto& system = in.scene.system();
  std::vector<Box> mark_boxes;
  for (const auto& beacon : in.beacons) {
    const auto g = coverage::hearing_geometry(beacon, system);
    const Vec2 at = to(beacon.position());
    const bool all_round = g.arc_rad >= 2 * kPi - 1e-9;
    const double lo = g.yaw_rad - g.arc_rad / 2, hi = g.yaw_rad + g.arc_rad / 2;
    if (g.d_min > 0.0) {
      std::vector<Vec2> outline;
      if (all_round) {
        outline = arc_points(beacon.position(), g.d_min, 0.0, 2 * kPi, 0.02);
      } else {
        const double inner = kSymbolPx / to.s;
        outline.push_back(beacon.position() + inner * Vec2{std::cos(lo), std::sin(lo)});
        for (const Vec2 q : arc_points(beacon.position(), g.d_min, lo, g.arc_rad, 0.02)) outline.push_back(q);
        outline.push_back(beacon.position() + inner * Vec2{std::cos(hi), std::sin(hi)});
      }
      for (auto& q : outline) q = to(q);
      for (const auto& d : dashes(outline, 5.0, 3.5)) p.stroke(d, 1.3, palette::beacon);
    }
    std::vector<Vec2> wedge;
    if (all_round) {
      for (const Vec2 q : arc_points({0, 0}, 0.6 * kSymbolPx, 0.0, 2 * kPi, 0.1)) wedge.push_back(at + q);
    } else {
      wedge.push_back(at);
      const int steps = std::max(2, static_cast<int>(std::ceil(g.arc_rad / 0.1)));
      for (int i = 0; i <= steps; ++i) wedge.push_back(at + kSymbolPx * pixel_direction(lo + g.arc_rad * i / steps));
    }
    p.fill({wedge}, palette::beacon);
    p.stroke(wedge, 1.3, palette::beacon_edge, true);
    const Box mark = detail::mark_around(wedge);
    // A mark off the labels' area can never be under a label; leaving it out keeps a room map
    // of a large building from testing every label against the whole house's beacons.
    if (detail::boxes_overlap(mark, label_area)) layout.take(mark);
    mark_boxes.push_back(mark);
  }
  return mark_boxes;
}

// A room's name and its note (its share), and where they go: `block` once placed, with a
// leader `tie` from `anchor` (a point inside the room) when placed beside the room.
struct RoomLabel {
  std::size_t room = 0;
  std::string name, note;
  int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
  Vec2 anchor;
  std::optional<Box> block;
  std::optional<std::pair<Vec2, Vec2>> tie;
};

// The rooms' labels (only the map's room on a room map), each placed inside its room where it
// fits clear of everything taken; a room too small for its label gets no block yet.
std::vector<RoomLabel> place_room_labels(const Labeller& labels, detail::LabelLayout& layout, const MapInputs& in,
                                         const MapOptions& o, const ToPixels& to) {
  const auto& plan = in.scene.plan();
  std::vector<RoomLabel> room_labels;
  for (std::size_t r = 0; r < plan.rooms.size(); ++r) {
    if (o.room && *o.room != r) continue;
    const auto& room = plan.rooms[r];
    const auto& rc = in.report.rooms[r];
    RoomLabel label;
    label.room = r;
    label.name = room.name.empty() ? room.id : room.name;
    label.note = left_out(in.report, room) ? "outdoor, no beacons"
                 : rc.navigable_m2 > 0.0   ? "localizable " + percent(rc.localizable_fraction)
                                           : "out of the robot's reach";
    std::tie(label.w1, label.h1) = labels.size(label.name, kRoomPx, true);
    std::tie(label.w2, label.h2) = labels.size(label.note, kRoomNotePx, false);
    const double w = std::max(label.w1, label.w2) + 4, h = label.h1 + label.h2;
    std::vector<Ring> obstacles;
    for (const auto& ob : room.obstacles) obstacles.push_back(mapped(ob.polygon, to));
    const Ring ring = mapped(room.polygon, to);
    const Vec2 centroid = ring_centroid(ring);
    label.anchor = geometry::point_in_ring(ring, centroid) ? centroid : ring.front();
    if (const auto c = place_label(ring, obstacles, layout.taken(), w, h, std::max(5.0, to.s / 10.0))) {
      const Box block{*c - Vec2{w / 2, h / 2}, *c + Vec2{w / 2, h / 2}};
      if (layout.free(block)) {  // not over the map's edge
        layout.take(block);
        label.block = block;
      }
    }
    room_labels.push_back(std::move(label));
  }
  return room_labels;
}

struct BeaconLabel {
  std::string text;
  Box box;
  std::optional<std::pair<Vec2, Vec2>> leader;
};

// The beacons' ids, each off the tip of its wedge when that is free, else in the nearest free
// place round the beacon, tied back by a leader; none where the map is full.
std::vector<BeaconLabel> place_beacon_labels(const Labeller& labels, detail::LabelLayout& layout, const MapInputs& in,
                                             const Layout& L, const std::vector<Box>& mark_boxes, double map_diagonal) {
  std::vector<BeaconLabel> beacon_labels;
  // A room map is a crop: a beacon whose symbol lies off it keeps no id on it, which would be
  // tied by a leader to something the picture does not show.
  const Box map_box{{static_cast<double>(L.map_x), static_cast<double>(L.map_y)},
                    {static_cast<double>(L.map_x + L.map_w), static_cast<double>(L.map_y + L.map_h)}};
  for (std::size_t i = 0; i < in.beacons.size(); ++i) {
    const auto& beacon = in.beacons[i];
    if (!detail::boxes_overlap(mark_boxes[i], map_box)) continue;
    const auto [w, h] = labels.size(beacon.id, kBeaconPx, true);
    const Vec2 at = L.to(beacon.position());
    const Vec2 d = pixel_direction(geometry::deg_to_rad(beacon.yaw_deg));
    const double reach = kSymbolPx + 2.0 + 0.5 * w * std::fabs(d.x) + 0.5 * h * std::fabs(d.y);
    auto box = layout.place(at + reach * d, at, w, h, 0.5 * h, 5.0 * kSymbolPx + w);
    if (!box) box = layout.place(at + reach * d, at, w, h, 5.0 * kSymbolPx + w, map_diagonal, 6.0);
    if (!box) continue;  // a map full of labels: the beacon keeps its symbol, not its id
    beacon_labels.push_back({beacon.id, *box, detail::leader(at, mark_boxes[i], *box)});
  }
  return beacon_labels;
}

// The obstacles' heights, centred on each where they fit and are free.
void draw_obstacle_heights(Labeller& labels, detail::LabelLayout& layout, const geometry::FloorPlan& plan,
                           const ToPixels& to) {
  for (const auto& room : plan.rooms) {
    for (const auto& obstacle : room.obstacles) {
      const Box b = geometry::bounds_of(mapped(obstacle.polygon, to));
      const std::string text = geometry::fixed(obstacle.height_m, 1) + " m";
      const auto [w, h] = labels.size(text, 10, false, 1);
      if (w + 2 > b.max.x - b.min.x || h > b.max.y - b.min.y) continue;
      const int x = static_cast<int>(std::lround((b.min.x + b.max.x - w) / 2));
      const int y = static_cast<int>(std::lround((b.min.y + b.max.y - h) / 2));
      const Box box{{static_cast<double>(x), static_cast<double>(y)},
                    {static_cast<double>(x + w), static_cast<double>(y + h)}};
      if (!layout.free(box)) continue;
      layout.take(box);
      labels.draw(text, 10, false, x, y, LabelBox::Kind::obstacle, palette::text, 1);
    }
  }
}

// Rooms too small for their labels: beside the room, tied to a point inside it; where even
// that is full, the name alone (the report gives the share).
void place_beside_rooms(std::vector<RoomLabel>& room_labels, detail::LabelLayout& layout, double map_diagonal) {
  for (auto& label : room_labels) {
    if (label.block) continue;
    const double w = std::max(label.w1, label.w2) + 4, h = label.h1 + label.h2;
    label.block = layout.place(label.anchor, label.anchor, w, h, 0.0, map_diagonal, 5.0);
    if (!label.block) {
      label.note.clear();
      label.block = layout.place(label.anchor, label.anchor, label.w1 + 4, label.h1, 0.0, map_diagonal, 4.0);
    }
    if (label.block) label.tie = detail::leader(label.anchor, Box{label.anchor, label.anchor}, *label.block);
  }
}

void draw_room_labels(Painter& p, Labeller& labels, const std::vector<RoomLabel>& room_labels) {
  for (const auto& label : room_labels) {
    if (!label.block) continue;  // nowhere free on the map
    const double cx = (label.block->min.x + label.block->max.x) / 2;
    const int y1 = static_cast<int>(label.block->min.y);
    labels.draw(label.name, kRoomPx, true, static_cast<int>(std::lround(cx - label.w1 / 2.0)), y1,
                LabelBox::Kind::room);
    if (label.tie) draw_leader(p, labels.boxes.back(), *label.tie, palette::faint_text);
    if (label.note.empty()) continue;
    labels.draw(label.note, kRoomNotePx, false, static_cast<int>(std::lround(cx - label.w2 / 2.0)), y1 + label.h1 - 2,
                LabelBox::Kind::room, palette::faint_text);
  }
}

void draw_beacon_labels(Painter& p, Labeller& labels, const std::vector<BeaconLabel>& beacon_labels) {
  for (const auto& b : beacon_labels) {
    const Rgba ink = palette::shaded(palette::beacon, 0.72);
    labels.draw(b.text, kBeaconPx, true, static_cast<int>(b.box.min.x), static_cast<int>(b.box.min.y),
                LabelBox::Kind::beacon, ink);
    if (b.leader) draw_leader(p, labels.boxes.back(), *b.leader, ink);
  }
}

// Labels, in the order that keeps the most of them: each room's name and share where they fit
// inside the room; the beacons' ids; the obstacles' heights where they fit; last the names of
// rooms too small for them, beside the room. Drawn once all are placed, rooms first.
void draw_labels(Painter& p, Labeller& labels, detail::LabelLayout& layout, const MapInputs& in, const MapOptions& o,
                 const Layout& L, const std::vector<Box>& mark_boxes) {
  const double map_diagonal = std::hypot(L.map_w, L.map_h);
  std::vector<RoomLabel> room_labels = place_room_labels(labels, layout, in, o, L.to);
  const std::vector<BeaconLabel> beacon_labels = place_beacon_labels(labels, layout, in, L, mark_boxes, map_diagonal);
  draw_obstacle_heights(labels, layout, in.scene.plan(), L.to);
  place_beside_rooms(room_labels, layout, map_diagonal);
  draw_room_labels(p, labels, room_labels);
  draw_beacon_labels(p, labels, beacon_labels);
}

// A metre's scale bar below the map, and a compass needle towards the plan's north
// (`north_deg`, up unless the plan says otherwise).
void draw_scale_bar(Painter& p, Labeller& labels, const Layout& L, double north_deg) {
  const double s = L.to.s;
  const double x0 = L.map_x + 4, y0 = L.map_y + L.map_h + 14, half = s / 2;
  const std::vector<Vec2> left{{x0, y0}, {x0 + half, y0}, {x0 + half, y0 + 6}, {x0, y0 + 6}};
  const std::vector<Vec2> right{{x0 + half, y0}, {x0 + s, y0}, {x0 + s, y0 + 6}, {x0 + half, y0 + 6}};
  p.fill({left}, palette::text);
  p.fill({right}, palette::background);
  p.stroke(std::vector<Vec2>{{x0, y0}, {x0 + s, y0}, {x0 + s, y0 + 6}, {x0, y0 + 6}}, 1.0, palette::text, true);
  labels.draw("1 m", 12, false, static_cast<int>(x0 + s + 6), static_cast<int>(y0) - 5, LabelBox::Kind::legend,
              palette::text, 0);
  const int nx = static_cast<int>(x0 + s + 6 + labels.size("1 m", 12, false, 0).first + 18);
  const Vec2 c{nx + 7.0, y0 + 3.0}, n = pixel_direction(geometry::deg_to_rad(north_deg));
  const Vec2 side{-n.y, n.x};
  p.stroke(std::vector<Vec2>{c - 7.0 * n, c + 7.0 * n}, 1.5, palette::text);
  p.fill({std::vector<Vec2>{c + 8.0 * n, c + 2.0 * n + 3.5 * side, c + 2.0 * n - 3.5 * side}}, palette::text);
  labels.draw("N", 12, true, nx + 18, static_cast<int>(y0) - 5, LabelBox::Kind::legend, palette::text, 0);
}

// The sidecar: the world-to-pixel transform, and what an overlay adds.
std::string top_sidecar(const Image& image, Layer layer, const ToPixels& to, const TopOverlay* overlay) {
  nlohmann::ordered_json sidecar = sidecar_head(View::top, layer, image.width, image.height);
  // The origin is a whole pixel by construction; the scale is written as given.
  if (to.s == std::round(to.s))
    sidecar["px_per_m"] = static_cast<long>(to.s);
  else
    sidecar["px_per_m"] = to.s;
  sidecar["origin_px"] = {static_cast<long>(to.c0), static_cast<long>(to.r0)};
  sidecar["y_down"] = true;
  if (overlay && overlay->sidecar) overlay->sidecar(sidecar);
  return sidecar.dump(2) + "\n";
}

}  // namespace

RenderedMap draw_top_view(RenderTarget& target, const Fonts& fonts, const MapInputs& in, const MapOptions& o, int ss,
                          const TopOverlay* overlay) {
  const auto& plan = in.scene.plan();
  const double s = o.px_per_m;
  const Box world = o.room ? geometry::bounds_of(plan.rooms[*o.room].polygon) : in.scene.bounds();
  const std::string title = overlay ? overlay->title : top_title(in, o);
  const std::string subtitle = overlay ? overlay->subtitle : top_subtitle(in, o);
  const LegendSpec spec = top_legend_spec(in, o, overlay);
  const Layout L = top_layout(fonts, world, s, title, subtitle, legend(nullptr, nullptr, fonts, spec, 0, 0));

  // llvmpipe draws at most 16384 pixels a side, supersampling included.
  constexpr int kMaxDrawn = 16384;
  if (L.width * ss > kMaxDrawn || L.height * ss > kMaxDrawn) {
    return failed(RenderedMap::Failure::options, "px_per_m: a map of " + std::to_string(L.width) + " x " +
                                                     std::to_string(L.height) + " pixels at " + geometry::fixed(s, 0) +
                                                     " px/m is larger than the " + std::to_string(kMaxDrawn / ss) +
                                                     " pixels a side that can be drawn; use a smaller scale");
  }
  Painter p(target, L.width, L.height, ss);
  if (!p.ok()) return failed(RenderedMap::Failure::backend, p.error());
  Labeller labels(p, fonts, in.scratch.labels);
  const ToPixels to = L.to;
  p.clear(palette::background);

  // The map, clipped to its area: floor, obstacles, the veil of a room map, walls and doors,
  // beacons, routes, then what an overlay draws.
  p.clip(L.map_x, L.map_y, L.map_w, L.map_h);
  draw_floor(p, in, o.layer, L, ss, overlay ? overlay->floor_fade : 0.0);
  draw_obstacles(p, plan, to, in.scene.system().ceiling_height_m);
  if (o.room) draw_veil(p, L, plan.rooms[*o.room].polygon);
  draw_walls(p, in.scene, to);
  // Labels may also use the gutter round the map (a crowded map's ids move there on leaders),
  // short of the subtitle, the legend and the scale bar.
  const Box label_area{{2.0, static_cast<double>(L.map_y - 10)},
                       {static_cast<double>(L.legend_x - 8), static_cast<double>(L.map_y + L.map_h + 8)}};
  detail::LabelLayout layout(label_area);
  const std::vector<Box> mark_boxes = draw_beacons(p, in, to, label_area, layout);
  // Circulation routes: the robot's ways through each room, under the labels.
  for (const auto& route : o.routes) {
    std::vector<Vec2> line;
    for (const Vec2 q : route) line.push_back(to(q));
    if (line.size() >= 2) p.stroke(line, kRoutePx, palette::route);
  }
  if (overlay && overlay->draw) overlay->draw(p, to);
  p.unclip();
  if (o.room) {
    // The crop cuts through the neighbours: a frame says where the picture ends.
    const double x0 = L.map_x - 0.5, y0 = L.map_y - 0.5, x1 = L.map_x + L.map_w + 0.5, y1 = L.map_y + L.map_h + 0.5;
    p.stroke(std::vector<Vec2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 1.0, Rgba{0xB0, 0xB0, 0xB0}, true);
  }

  draw_labels(p, labels, layout, in, o, L, mark_boxes);
  labels.draw(title, kTitlePx, true, kPad - Labeller::kHalo, kPad - Labeller::kHalo, LabelBox::Kind::title,
              palette::text, 0);
  labels.draw(subtitle, kSubtitlePx, false, kPad, kPad + fonts.height(kTitlePx, true) + 2, LabelBox::Kind::title,
              palette::faint_text, 0);
  legend(&p, &labels, fonts, spec, L.legend_x, L.map_y);
  draw_scale_bar(p, labels, L, plan.north());

  labels.flush();
  RenderedMap out;
  out.image = p.finish();
  out.labels = std::move(labels.boxes);
  for (std::size_t i = 0; i < in.beacons.size(); ++i)
    out.marks.push_back(detail::as_mark(in.beacons[i].id, mark_boxes[i]));
  out.sidecar_json = top_sidecar(out.image, o.layer, to, overlay);
  return out;
}

}  // namespace sappo::render
