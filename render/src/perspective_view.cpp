// The 3D view: the house in perspective from above its south-west corner, walls to the ceiling,
// the floor coloured by the count layer, each beacon at its height with its emission cone.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "sappo/coverage/hearing.hpp"
#include "label_layout.hpp"
#include "views.hpp"

namespace sappo::render {
namespace {

using geometry::kPi;

constexpr int kPad = 16, kTitlePx = 20, kSubtitlePx = 13;

// Row-major 4 × 4 for readable algebra; GL gets the transpose.
struct Mat4 {
  std::array<double, 16> m{};
  double& operator()(int r, int c) { return m[static_cast<std::size_t>(r * 4 + c)]; }
  double operator()(int r, int c) const { return m[static_cast<std::size_t>(r * 4 + c)]; }
  static Mat4 identity() {
    Mat4 i;
    for (int k = 0; k < 4; ++k) i(k, k) = 1.0;
    return i;
  }
  friend Mat4 operator*(const Mat4& a, const Mat4& b) {
    Mat4 out;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        double s = 0.0;
        for (int k = 0; k < 4; ++k) s += a(r, k) * b(k, c);
        out(r, c) = s;
      }
    }
    return out;
  }
  std::array<double, 4> apply(Vec3 p) const {
    std::array<double, 4> out{};
    for (int r = 0; r < 4; ++r)
      out[static_cast<std::size_t>(r)] =
          (*this)(r, 0) * p.x + (*this)(r, 1) * p.y + (*this)(r, 2) * p.z + (*this)(r, 3);
    return out;
  }
  Matrix4 column_major() const {
    Matrix4 out{};
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) out[static_cast<std::size_t>(c * 4 + r)] = (*this)(r, c);
    }
    return out;
  }
};

Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross3(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 unit(Vec3 a) {
  const double n = std::sqrt(dot3(a, a));
  return {a.x / n, a.y / n, a.z / n};
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = unit(sub(target, eye));
  const Vec3 s = unit(cross3(f, up));
  const Vec3 u = cross3(s, f);
  Mat4 v = Mat4::identity();
  v(0, 0) = s.x, v(0, 1) = s.y, v(0, 2) = s.z, v(0, 3) = -dot3(s, eye);
  v(1, 0) = u.x, v(1, 1) = u.y, v(1, 2) = u.z, v(1, 3) = -dot3(u, eye);
  v(2, 0) = -f.x, v(2, 1) = -f.y, v(2, 2) = -f.z, v(2, 3) = dot3(f, eye);
  return v;
}

Mat4 perspective(double fov_y_rad, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fov_y_rad / 2.0);
  Mat4 p;
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2.0 * far * near / (near - far);
  p(3, 2) = -1.0;
  return p;
}

struct Camera {
  Vec3 eye, target;
  double fov_y_deg = 30.0;
  Mat4 clip_from_world;
};

// Looks at the house from the south-south-west, 62° above the horizon, then scales and shifts
// the picture (after projection, so perspective is unchanged) until the house fills the frame.
Camera frame_house(const geometry::Box& b, double ceiling, int width, int height, int top_reserved) {
  Camera cam;
  const Vec3 centre{(b.min.x + b.max.x) / 2, (b.min.y + b.max.y) / 2, 0.0};
  const double diag = std::hypot(b.max.x - b.min.x, b.max.y - b.min.y, ceiling);
  const double azimuth = geometry::deg_to_rad(-110.0), elevation = geometry::deg_to_rad(62.0);
  const double dist = 1.9 * diag;
  cam.target = centre;
  cam.eye = {centre.x + dist * std::cos(elevation) * std::cos(azimuth),
             centre.y + dist * std::cos(elevation) * std::sin(azimuth), centre.z + dist * std::sin(elevation)};
  const double aspect = static_cast<double>(width) / height;
  const Mat4 pv = perspective(geometry::deg_to_rad(cam.fov_y_deg), aspect, std::max(0.1, dist - diag), dist + diag) *
                  look_at(cam.eye, cam.target, {0, 0, 1});
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{(k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? ceiling : 0.0};
    const auto c = pv.apply(corner);
    x0 = std::min(x0, c[0] / c[3]), x1 = std::max(x1, c[0] / c[3]);
    y0 = std::min(y0, c[1] / c[3]), y1 = std::max(y1, c[1] / c[3]);
  }
  // Target box in NDC: a margin all round, the top strip kept for the title.
  const double margin = 0.05, top = 1.0 - 2.0 * top_reserved / height;
  const double tx0 = -1 + margin, tx1 = 1 - margin, ty0 = -1 + margin, ty1 = top - margin;
  const double scale = std::min((tx1 - tx0) / (x1 - x0), (ty1 - ty0) / (y1 - y0));
  const double ox = (tx0 + tx1) / 2 - scale * (x0 + x1) / 2, oy = (ty0 + ty1) / 2 - scale * (y0 + y1) / 2;
  // x_ndc' = scale·x_ndc + ox is, before the divide by w, x' = scale·x + ox·w: a matrix applied
  // after the projection, where the fourth coordinate is w.
  Mat4 w_mix = Mat4::identity();
  w_mix(0, 0) = scale;
  w_mix(1, 1) = scale;
  w_mix(0, 3) = ox;
  w_mix(1, 3) = oy;
  cam.clip_from_world = w_mix * pv;
  return cam;
}

// Pixel of a world point (column right, row down) and whether it is in front of the camera.
bool project(const Mat4& m, Vec3 p, int width, int height, Vec2* out) {
  const auto c = m.apply(p);
  if (c[3] <= 1e-9) return false;
  *out = {(c[0] / c[3] + 1.0) / 2.0 * width, (1.0 - c[1] / c[3]) / 2.0 * height};
  return true;
}

// Horizontal distance from `from` along `dir` to the first wall, at most `limit`.
double distance_to_wall(Vec2 from, Vec2 dir, double limit, const std::vector<geometry::Segment>& walls) {
  double best = limit;
  for (const auto& w : walls) {
    const Vec2 e = w.b - w.a;
    const double den = geometry::cross(dir, e);
    if (std::fabs(den) < 1e-12) continue;
    const Vec2 d = w.a - from;
    const double t = geometry::cross(d, e) / den;
    const double u = geometry::cross(d, dir) / den;
    // Ends of wall pieces count: a ray through the point where two pieces meet must stop.
    if (t > 1e-9 && u >= -1e-9 && u <= 1.0 + 1e-9) best = std::min(best, t);
  }
  return best;
}

void quad(std::vector<Vertex>& out, Vec3 a, Vec3 b, Vec3 c, Vec3 d, Rgba colour) {
  auto v = [&](Vec3 p) {
    out.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), colour});
  };
  v(a), v(b), v(c), v(a), v(c), v(d);
}

// Lambert shading of a vertical face with outward normal n, light from the south-west above.
Rgba lit(Rgba base, Vec2 n) {
  const Vec2 light{-0.45, -0.89};
  return palette::shaded(base, 0.70 + 0.30 * std::max(0.0, geometry::dot(n, light)));
}

// A vertical box along a wall segment, `thickness` across, from z0 to z1.
void wall_box(std::vector<Vertex>& sides, std::vector<Vertex>& tops, const geometry::Segment& s, double thickness,
              double z0, double z1, Rgba side, Rgba top) {
  const double len = s.length();
  if (len <= 0.0) return;
  const Vec2 u = (1.0 / len) * (s.b - s.a);
  const Vec2 n{-u.y, u.x};
  const double h = thickness / 2;
  const Vec2 a0 = s.a - h * u + h * n, b0 = s.b + h * u + h * n;  // one face
  const Vec2 a1 = s.a - h * u - h * n, b1 = s.b + h * u - h * n;  // the other
  auto at = [](Vec2 p, double z) { return Vec3{p.x, p.y, z}; };
  quad(sides, at(a0, z0), at(b0, z0), at(b0, z1), at(a0, z1), lit(side, n));
  quad(sides, at(b1, z0), at(a1, z0), at(a1, z1), at(b1, z1), lit(side, -1.0 * n));
  quad(sides, at(a1, z0), at(a0, z0), at(a0, z1), at(a1, z1), lit(side, -1.0 * u));
  quad(sides, at(b0, z0), at(b1, z0), at(b1, z1), at(b0, z1), lit(side, u));
  quad(tops, at(a0, z1), at(b0, z1), at(b1, z1), at(a1, z1), top);
}

// The corners of the small box that stands for a beacon: 12 cm along its wall, 10 cm out of
// it, 10 cm tall, facing `yaw` (the drawing below and the labels' marks share it).
constexpr double kBeaconHalfWidth = 0.06, kBeaconDepth = 0.10, kBeaconHalfHeight = 0.05;
std::array<Vec3, 8> beacon_box_corners(Vec2 at, double z, double yaw) {
  const Vec2 d{std::cos(yaw), std::sin(yaw)}, n{-d.y, d.x};
  std::array<Vec3, 8> out;
  int k = 0;
  for (const double a : {0.0, kBeaconDepth}) {
    for (const double b : {-kBeaconHalfWidth, kBeaconHalfWidth}) {
      const Vec2 q = at + a * d + b * n;
      for (const double dz : {-kBeaconHalfHeight, kBeaconHalfHeight})
        out[static_cast<std::size_t>(k++)] = {q.x, q.y, z + dz};
    }
  }
  return out;
}

// The floor, as a texture of 1 cm texels filtered bilinearly: a perspective view has no fixed
// scale to sample at. A house wider than 40.96 m gets coarser texels, at most 4096 a side:
// what llvmpipe takes as a texture, and a bounded memory for rooms kilometres apart.
void draw_floor(Painter& p, const MapInputs& in) {
  constexpr int kMaxTexels = 4096;
  const geometry::Box b = in.scene.bounds();
  const double cell = std::max(0.01, std::max(b.max.x - b.min.x, b.max.y - b.min.y) / kMaxTexels);
  coverage::GridSpec samples;
  samples.cell = cell;
  samples.origin = b.min;
  samples.nx = std::min(kMaxTexels, std::max(1, static_cast<int>(std::ceil((b.max.x - b.min.x) / cell))));
  samples.ny = std::min(kMaxTexels, std::max(1, static_cast<int>(std::ceil((b.max.y - b.min.y) / cell))));
  // Hatch lines 14 cm apart, 3 cm wide across x, in texels.
  const int hatch_period = std::max(2, static_cast<int>(std::lround(0.14 / cell)));
  const int hatch_width = std::max(1, static_cast<int>(std::lround(0.03 / cell)));
  floor_texels(in, Layer::count, samples, hatch_period, hatch_width, Rgba{255, 255, 255, 0}, in.scratch.floor);
  const Texture floor = p.upload(samples.nx, samples.ny, in.scratch.floor, true);
  p.image(floor, samples.origin, samples.origin + Vec2{samples.nx * cell, samples.ny * cell}, 0.0, true);
}

// Obstacles as prisms shaded by height, from their base (a wall cabinet hangs) to their top.
void draw_obstacles(Painter& p, const geometry::FloorPlan& plan, double ceiling) {
  std::vector<Vertex> solid;
  for (const auto& room : plan.rooms) {
    for (const auto& ob : room.obstacles) {
      const double h = std::min(ob.height_m, ceiling);
      const double z0 = std::min(ob.base_m, h);
      const Rgba c = palette::obstacle(ob.height_m, ceiling);
      const auto& ring = ob.polygon;  // counter-clockwise: the outward normal is on the right
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
        const double len = geometry::distance(a, b);
        if (len <= 0.0) continue;
        const Vec2 n{(b.y - a.y) / len, -(b.x - a.x) / len};
        quad(solid, {a.x, a.y, z0}, {b.x, b.y, z0}, {b.x, b.y, h}, {a.x, a.y, h}, lit(c, n));
      }
    }
  }
  p.triangles(solid);
  for (const auto& room : plan.rooms) {
    for (const auto& ob : room.obstacles) {
      p.fill({ob.polygon}, palette::obstacle(ob.height_m, ceiling), std::min(ob.height_m, ceiling));
    }
  }
}

// Beacons: small red boxes on their walls.
void draw_beacon_boxes(Painter& p, const MapInputs& in) {
  std::vector<Vertex> beacon_boxes;
  for (const auto& b : in.beacons) {
    const auto g = coverage::hearing_geometry(b, in.scene.system());
    const Vec2 d{std::cos(g.yaw_rad), std::sin(g.yaw_rad)};
    const Vec2 c = b.position() + (kBeaconDepth / 2) * d;
    const geometry::Segment s{c - kBeaconHalfWidth * Vec2{-d.y, d.x}, c + kBeaconHalfWidth * Vec2{-d.y, d.x}};
    wall_box(beacon_boxes, beacon_boxes, s, kBeaconDepth, b.z - kBeaconHalfHeight, b.z + kBeaconHalfHeight,
             palette::beacon, palette::beacon);
  }
  p.triangles(beacon_boxes);
}

// Wall tops opaque, so that the plan reads; wall faces and closed doors translucent, so that
// the floor behind them shows. Leaves depth writes off for what is translucent after them.
void draw_walls(Painter& p, const MapInputs& in, double ceiling) {
  std::vector<Vertex> wall_sides, wall_tops;
  constexpr Rgba kWallSide{0xF2, 0xF0, 0xEC, 80}, kWallTop{0x3C, 0x3C, 0x3C};
  for (const auto& w : in.scene.walls()) wall_box(wall_sides, wall_tops, w, 0.07, 0.0, ceiling, kWallSide, kWallTop);
  std::vector<Vertex> doors, door_tops;
  constexpr Rgba kDoor{palette::closed_door.r, palette::closed_door.g, palette::closed_door.b, 200};
  for (const auto& op : in.scene.plan().openings) {
    if (!op.closed) continue;
    wall_box(doors, door_tops, op.segment, 0.09, 0.0, std::min(2.05, ceiling), kDoor, kDoor);
  }
  p.triangles(wall_tops);
  p.set_depth(true, false);
  p.triangles(doors, true);
  p.triangles(door_tops, true);
  p.triangles(wall_sides, true);
}

// Emission cones: the beacon's vertical cone swept over its arc, to the first wall.
void draw_cones(Painter& p, const MapInputs& in, double ceiling) {
  std::vector<Vertex> cones, cone_edges;
  constexpr Rgba kCone{palette::beacon.r, palette::beacon.g, palette::beacon.b, 14};
  constexpr Rgba kConeEdge{palette::beacon.r, palette::beacon.g, palette::beacon.b, 150};
  for (const auto& b : in.beacons) {
    const auto g = coverage::hearing_geometry(b, in.scene.system());
    if (g.hears_nothing()) continue;
    const double down = geometry::deg_to_rad(b.tilt_deg + b.cone_deg / 2);
    const int bearings =
        std::max(4, static_cast<int>(std::ceil(std::min(g.arc_rad, 2 * kPi) / geometry::deg_to_rad(3.0))));
    constexpr int kRadial = 8;
    const double start = g.yaw_rad - std::min(g.arc_rad, 2 * kPi) / 2;
    const double sweep = std::min(g.arc_rad, 2 * kPi);
    std::vector<double> reach(static_cast<std::size_t>(bearings) + 1);
    // Rays start a centimetre into the room: a beacon sits on its own wall, and a ray along
    // that wall would otherwise meet it nowhere.
    const Vec2 from = b.position() + 0.01 * Vec2{std::cos(g.yaw_rad), std::sin(g.yaw_rad)};
    for (int i = 0; i <= bearings; ++i) {
      const double t = start + sweep * i / bearings;
      reach[static_cast<std::size_t>(i)] =
          distance_to_wall(from, {std::cos(t), std::sin(t)}, g.d_max, in.scene.walls());
    }
    // The cone's lower surface: where sound comes down towards the robot's emitters.
    auto point = [&](int i, double f) {
      const double t = start + sweep * i / bearings;
      const double d = reach[static_cast<std::size_t>(i)] * f;
      const double z = std::clamp(b.z - d * std::tan(down), 0.01, ceiling);
      return Vec3{b.x + d * std::cos(t), b.y + d * std::sin(t), z};
    };
    auto edge = [&](Vec3 a, Vec3 c) {
      cone_edges.push_back({static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z), kConeEdge});
      cone_edges.push_back({static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z), kConeEdge});
    };
    for (int i = 0; i < bearings; ++i) {
      for (int k = 0; k < kRadial; ++k) {
        const double f0 = static_cast<double>(k) / kRadial, f1 = static_cast<double>(k + 1) / kRadial;
        quad(cones, point(i, f0), point(i + 1, f0), point(i + 1, f1), point(i, f1), kCone);
        // Outline: the arc's two edge rays and the far rim where the cone meets a wall.
        if (i == 0) edge(point(0, f0), point(0, f1));
        if (i == bearings - 1) edge(point(bearings, f0), point(bearings, f1));
      }
      edge(point(i, 1.0), point(i + 1, 1.0));
    }
  }
  p.triangles(cones, true);
  p.lines(cone_edges, 1.0, true);
}

void draw_titles(Labeller& labels, const Fonts& fonts, const MapInputs& in, const MapOptions& o) {
  const auto& plan = in.scene.plan();
  const auto& system = in.scene.system();
  std::string title = o.title;
  if (title.empty())
    title = (plan.name.empty() ? std::string("Floor plan") : plan.name) + ": beacons that hear the robot, in 3D";
  labels.draw(title, kTitlePx, true, kPad, kPad, LabelBox::Kind::title, palette::text, 0);
  labels.draw(
      std::to_string(in.beacons.size()) + " beacons at " +
          std::to_string(static_cast<int>(std::lround(system.beacon_height_m * 100))) +
          " cm with their emission cones up to the first wall; walls " +
          std::to_string(static_cast<int>(std::lround(system.ceiling_height_m * 100))) + " cm high, shown translucent",
      kSubtitlePx, false, kPad, kPad + fonts.height(kTitlePx, true) + 2, LabelBox::Kind::title, palette::faint_text, 0);
}

// Each beacon's box as the camera sees it, taken in `layout` as a mark no label covers; none
// for a beacon behind the camera.
std::vector<std::optional<geometry::Box>> beacon_marks(const MapInputs& in, const Camera& cam, const MapOptions& o,
                                                       detail::LabelLayout& layout) {
  std::vector<std::optional<geometry::Box>> mark_of(in.beacons.size());
  for (std::size_t i = 0; i < in.beacons.size(); ++i) {
    const auto& b = in.beacons[i];
    const auto c = beacon_box_corners(b.position(), b.z, coverage::hearing_geometry(b, in.scene.system()).yaw_rad);
    std::vector<Vec2> seen;
    for (const Vec3& q : c) {
      Vec2 px;
      if (project(cam.clip_from_world, q, o.width, o.height, &px)) seen.push_back(px);
    }
    if (seen.size() != c.size()) continue;  // behind the camera: no mark, no id
    mark_of[i] = detail::mark_around(seen);
    layout.take(*mark_of[i]);
  }
  return mark_of;
}

// The legend, in the first corner where it hides no beacon (the house fills the picture), else
// where it hides the fewest; it and every label drawn so far are then taken in `layout`.
void draw_legend(Painter& p, Labeller& labels, const Fonts& fonts, const MapOptions& o,
                 const std::vector<std::optional<geometry::Box>>& mark_of, detail::LabelLayout& layout) {
  LegendSpec spec;
  spec.layer = Layer::count;
  spec.plan_items = false;
  const int legend_h = legend(nullptr, nullptr, fonts, spec, 0, 0);
  const int title_bottom = kPad + fonts.height(kTitlePx, true) + 2 + fonts.height(kSubtitlePx, false) + 8;
  const std::array<std::pair<int, int>, 3> corners{{{kPad, o.height - kPad - legend_h},
                                                    {o.width - kPad - kLegendWidth, o.height - kPad - legend_h},
                                                    {o.width - kPad - kLegendWidth, title_bottom}}};
  auto legend_box = [&](std::pair<int, int> c) {
    return geometry::Box{{static_cast<double>(c.first), static_cast<double>(c.second)},
                         {static_cast<double>(c.first + kLegendWidth), static_cast<double>(c.second + legend_h)}};
  };
  std::size_t corner = 0, fewest = mark_of.size() + 1;
  for (std::size_t k = 0; k < corners.size() && fewest > 0; ++k) {
    const auto hidden = static_cast<std::size_t>(std::count_if(mark_of.begin(), mark_of.end(), [&](const auto& m) {
      return m && detail::boxes_overlap(legend_box(corners[k]), *m);
    }));
    if (hidden < fewest) fewest = hidden, corner = k;
  }
  legend(&p, &labels, fonts, spec, corners[corner].first, corners[corner].second);
  for (const auto& box : labels.boxes) {
    layout.take({{static_cast<double>(box.x0), static_cast<double>(box.y0)},
                 {static_cast<double>(box.x1), static_cast<double>(box.y1)}});
  }
  layout.take(legend_box(corners[corner]));
}

// Each room's name at its centroid on the floor (a point of the room when the centroid is
// outside it), else in the nearest free place, tied back by a leader.
void draw_room_names(Painter& p, Labeller& labels, const MapInputs& in, const Camera& cam, const MapOptions& o,
                     detail::LabelLayout& layout) {
  const double diagonal = std::hypot(o.width, o.height);
  for (const auto& room : in.scene.plan().rooms) {
    Vec2 c = ring_centroid(room.polygon);
    if (!geometry::point_in_ring(room.polygon, c)) c = room.polygon.front();
    Vec2 px;
    if (!project(cam.clip_from_world, {c.x, c.y, 0.0}, o.width, o.height, &px)) continue;
    const std::string name = room.name.empty() ? room.id : room.name;
    const auto [w, h] = labels.size(name, 14, true);
    const auto box = layout.place(px, px, w, h, 0.0, diagonal / 4, 4.0);
    if (!box) continue;
    labels.draw(name, 14, true, static_cast<int>(box->min.x), static_cast<int>(box->min.y), LabelBox::Kind::room);
    if (const auto tie = detail::leader(px, geometry::Box{px, px}, *box))
      draw_leader(p, labels.boxes.back(), *tie, palette::faint_text);
  }
}

// Each seen beacon's id, preferred above a point a little into the room, so that beacons back
// to back on one wall keep their ids apart; else the nearest free place, tied back by a leader.
void draw_beacon_ids(Painter& p, Labeller& labels, const MapInputs& in, const Camera& cam, const MapOptions& o,
                     const std::vector<std::optional<geometry::Box>>& mark_of, detail::LabelLayout& layout) {
  const double diagonal = std::hypot(o.width, o.height);
  for (std::size_t i = 0; i < in.beacons.size(); ++i) {
    if (!mark_of[i]) continue;
    const auto& b = in.beacons[i];
    const Vec2 centre = 0.5 * (mark_of[i]->min + mark_of[i]->max);
    const double yaw = geometry::deg_to_rad(b.yaw_deg);
    const Vec3 at{b.x + 0.3 * std::cos(yaw), b.y + 0.3 * std::sin(yaw), b.z + 0.12};
    Vec2 want;
    if (!project(cam.clip_from_world, at, o.width, o.height, &want)) want = centre;
    const auto [w, h] = labels.size(b.id, 12, true);
    const Vec2 preferred = want - Vec2{0.0, 0.5 * h};
    auto box = layout.place(preferred, centre, w, h, 0.5 * h, 4.0 * h + w);
    if (!box) box = layout.place(preferred, centre, w, h, 4.0 * h + w, diagonal, 6.0);
    if (!box) continue;  // a picture full of labels: the beacon keeps its box, not its id
    const Rgba ink = palette::shaded(palette::beacon, 0.72);
    labels.draw(b.id, 12, true, static_cast<int>(box->min.x), static_cast<int>(box->min.y), LabelBox::Kind::beacon,
                ink);
    if (const auto tie = detail::leader(centre, *mark_of[i], *box)) draw_leader(p, labels.boxes.back(), *tie, ink);
  }
}

// The sidecar: the camera, and the matrix that takes a world point to its pixel.
std::string perspective_sidecar(const Camera& cam, const MapOptions& o) {
  nlohmann::ordered_json sidecar = sidecar_head(View::perspective, Layer::count, o.width, o.height);
  sidecar["eye"] = {cam.eye.x, cam.eye.y, cam.eye.z};
  sidecar["target"] = {cam.target.x, cam.target.y, cam.target.z};
  sidecar["up"] = {0, 0, 1};
  sidecar["fov_y_deg"] = cam.fov_y_deg;
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int r = 0; r < 4; ++r) {
    rows.push_back(
        {cam.clip_from_world(r, 0), cam.clip_from_world(r, 1), cam.clip_from_world(r, 2), cam.clip_from_world(r, 3)});
  }
  sidecar["clip_from_world"] = rows;
  sidecar["pixel"] =
      "column = (x/w + 1) / 2 * width, row = (1 - y/w) / 2 * height, (x, y, z, w) = clip_from_world * (X, Y, Z, 1)";
  return sidecar.dump(2) + "\n";
}

}  // namespace

RenderedMap draw_perspective_view(RenderTarget& target, const Fonts& fonts, const MapInputs& in, const MapOptions& o,
                                  int ss) {
  const double ceiling = in.scene.system().ceiling_height_m;
  const int title_h = kPad + fonts.height(kTitlePx, true) + fonts.height(kSubtitlePx, false) + 8;
  const Camera cam = frame_house(in.scene.bounds(), ceiling, o.width, o.height, title_h);

  Painter p(target, o.width, o.height, ss);
  if (!p.ok()) return failed(RenderedMap::Failure::backend, p.error());
  p.clear(palette::background);
  p.world_space(cam.clip_from_world.column_major());
  // The floor first, without depth: everything else stands on it.
  p.set_depth(false, false);
  draw_floor(p, in);
  p.set_depth(true, true);
  draw_obstacles(p, in.scene.plan(), ceiling);
  draw_beacon_boxes(p, in);
  draw_walls(p, in, ceiling);
  draw_cones(p, in, ceiling);

  // Overlays in pixels: room names, beacon ids, title, legend. The title is drawn first and
  // kept clear; then each beacon's box, as the camera sees it, is a mark no label covers; then
  // the legend; then the rooms' names and the beacons' ids go where they are preferred when
  // free, else to the nearest free place, tied back by a leader.
  p.pixel_space();
  Labeller labels(p, fonts, in.scratch.labels);
  draw_titles(labels, fonts, in, o);
  detail::LabelLayout layout(geometry::Box{{0.0, 0.0}, {static_cast<double>(o.width), static_cast<double>(o.height)}});
  const std::vector<std::optional<geometry::Box>> mark_of = beacon_marks(in, cam, o, layout);
  draw_legend(p, labels, fonts, o, mark_of, layout);
  draw_room_names(p, labels, in, cam, o, layout);
  draw_beacon_ids(p, labels, in, cam, o, mark_of, layout);

  labels.flush();
  RenderedMap out;
  out.image = p.finish();
  out.labels = std::move(labels.boxes);
  for (std::size_t i = 0; i < in.beacons.size(); ++i) {
    if (mark_of[i]) out.marks.push_back(detail::as_mark(in.beacons[i].id, *mark_of[i]));
  }
  out.sidecar_json = perspective_sidecar(cam, o);
  return out;
}

}  // namespace sappo::render
