// Doors and windows (§13): a door between two rooms is an opening on the first room's wall,
// as thick as the gap between the rooms; a door to the outside and every window mark their
// wall as no place for a beacon (no_mount).
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "mapping.hpp"

namespace sappo::sweethome::detail {
namespace {

using geometry::Segment;
using geometry::Vec2;

constexpr std::array<const char*, 8> kDoorWords = {"door", "porte", "puerta", "tür", "tuer", "porta", "deur", "gate"};
constexpr std::array<const char*, 7> kWindowWords = {"window",  "fenêtre",  "fenetre", "ventana",
                                                     "fenster", "finestra", "janela"};

bool mentions(const Piece& p, const auto& words) {
  const std::string text = lower(p.name + " " + p.catalog_id);
  return std::any_of(words.begin(), words.end(), [&](const char* w) { return text.find(w) != std::string::npos; });
}

// A door reaches the floor and is called a door, or at least not a window (§13).
bool is_door(const Piece& p) {
  if (p.elevation > 5.0) return false;
  return mentions(p, kDoorWords) || !mentions(p, kWindowWords);
}

// The door or window in the floor plan's frame: the middle of the wall it sits in, the
// direction along its width and across the wall, its width and the wall's half thickness.
struct Frame {
  Vec2 middle, along, across;
  double half_width = 0, half_wall = 0;
};

Frame frame_of(const Piece& p) {
  const auto c = p.corners();  // back left, back right, front right, front left
  Frame f;
  const Vec2 bl = plan_point(c[0]), br = plan_point(c[1]), fl = plan_point(c[3]);
  const double depth = p.depth / 100.0;
  f.along = (1.0 / geometry::norm(br - bl)) * (br - bl);
  f.across = (1.0 / geometry::norm(fl - bl)) * (fl - bl);
  f.half_width = p.width / 200.0;
  // wallThickness and wallDistance are fractions of the depth, measured from the back side.
  const double thickness = std::clamp(p.wall_thickness, 0.0, 1.0) * depth;
  f.middle = 0.5 * (bl + br) + (p.wall_distance * depth + thickness / 2) * f.across;
  f.half_wall = thickness / 2;
  return f;
}

// The room on one side (direction `dir`) of the wall: the first whose floor a probe meets just
// beyond the wall's face, a little further out each time (rooms drawn short of the wall).
int room_on_side(const Context& ctx, const Frame& f, Vec2 dir) {
  for (double extra : {0.02, 0.05, 0.10, 0.20, 0.30}) {
    const int r = ctx.room_at(f.middle + (f.half_wall + extra) * dir);
    if (r >= 0) return r;
  }
  return -1;
}

// Where the room's wall facing the door is: the edge of `room` parallel to the door nearest
// the wall's face on the side `dir`, its offset from the middle along `dir`, and the span of
// the door's width it covers ([lo, hi] along `along`).
struct Face {
  double offset = 0, lo = 0, hi = 0;
};

std::optional<Face> face_of(const Context& ctx, int room, const Frame& f, Vec2 dir) {
  const auto& ring = ctx.plan.rooms[static_cast<std::size_t>(room)].polygon;
  std::optional<Face> best;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const Vec2 e = b - a;
    const double len = geometry::norm(e);
    if (len < 1e-6 || std::abs(geometry::cross((1.0 / len) * e, f.along)) > 0.02) continue;  // within ~1°
    const double oa = geometry::dot(a - f.middle, dir), ob = geometry::dot(b - f.middle, dir);
    const double offset = (oa + ob) / 2;
    if (offset < -f.half_wall - 0.05 || offset > f.half_wall + 0.35) continue;
    double lo =
        std::max(-f.half_width, std::min(geometry::dot(a - f.middle, f.along), geometry::dot(b - f.middle, f.along)));
    double hi =
        std::min(f.half_width, std::max(geometry::dot(a - f.middle, f.along), geometry::dot(b - f.middle, f.along)));
    if (hi - lo < 0.05) continue;
    if (!best || std::abs(offset - f.half_wall) < std::abs(best->offset - f.half_wall)) best = Face{offset, lo, hi};
  }
  return best;
}

Segment on_face(const Frame& f, Vec2 dir, double offset, double lo, double hi) {
  const Vec2 base = f.middle + offset * dir;
  return {base + lo * f.along, base + hi * f.along};
}

bool on_boundary(const geometry::Ring& ring, const Segment& s) {
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    if (geometry::distance_to_ring_boundary(ring, s.a + t * (s.b - s.a)) > 0.005) return false;
  }
  return true;
}

bool overlaps_opening(const Context& ctx, const Segment& s) {
  for (const auto& o : ctx.plan.openings) {
    const Vec2 d = o.segment.b - o.segment.a;
    const double len = geometry::norm(d);
    const Vec2 u = (1.0 / len) * d;
    if (std::abs(geometry::cross(u, s.a - o.segment.a)) > 1e-3 ||
        std::abs(geometry::cross(u, s.b - o.segment.a)) > 1e-3)
      continue;
    const double t0 = geometry::dot(s.a - o.segment.a, u), t1 = geometry::dot(s.b - o.segment.a, u);
    if (std::min(std::max(t0, t1), len) - std::max(std::min(t0, t1), 0.0) > 1e-6) return true;
  }
  return false;
}

// A no_mount stretch on the side `dir` of the wall; false when the room's wall is not there.
bool mark_no_mount(Context& ctx, int room, const Frame& f, Vec2 dir) {
  const auto face = face_of(ctx, room, f, dir);
  if (!face) return false;
  auto& r = ctx.plan.rooms[static_cast<std::size_t>(room)];
  const Segment s = on_face(f, dir, face->offset, face->lo, face->hi);
  if (!on_boundary(r.polygon, s)) return false;
  r.no_mount.push_back(s);
  return true;
}

}  // namespace

void map_doors_and_windows(Context& ctx) {
  int next_id = 1;
  for (const auto& p : ctx.home.pieces) {
    const bool door_or_window = p.kind == Piece::Kind::door_or_window || p.door_or_window_flag;
    if (!door_or_window || !ctx.on_level(p.level)) continue;
    if (!p.visible) {
      ctx.leave_out(p.where, "invisible");
      continue;
    }
    if (p.width <= 0 || p.depth <= 0) {
      ctx.leave_out(p.where, "no width or depth");
      continue;
    }
    const Frame f = frame_of(p);
    const int back = room_on_side(ctx, f, -1.0 * f.across);
    const int front = room_on_side(ctx, f, f.across);
    const bool door = is_door(p);
    if (back < 0 && front < 0) {
      ctx.leave_out(p.where, "not in the wall of any room of this level");
      continue;
    }
    if (door && back >= 0 && front >= 0 && back != front) {
      // The first room is the one listed first in the floor plan.
      const int a = std::min(back, front), b = std::max(back, front);
      const Vec2 to_a = a == back ? -1.0 * f.across : f.across;
      const Vec2 to_b = -1.0 * to_a;
      const auto fa = face_of(ctx, a, f, to_a), fb = face_of(ctx, b, f, to_b);
      if (fa && fb) {
        const double lo = std::max(fa->lo, fb->lo), hi = std::min(fa->hi, fb->hi);
        geometry::Opening o;
        o.id = "door-" + std::to_string(next_id);
        o.rooms = {ctx.plan.rooms[static_cast<std::size_t>(a)].id, ctx.plan.rooms[static_cast<std::size_t>(b)].id};
        o.segment = on_face(f, to_a, fa->offset, lo, hi);
        o.wall_thickness_m = std::max(0.0, fa->offset + fb->offset);
        const Segment far = on_face(f, to_b, fb->offset, lo, hi);
        if (hi - lo >= 0.10 && on_boundary(ctx.plan.rooms[static_cast<std::size_t>(a)].polygon, o.segment) &&
            on_boundary(ctx.plan.rooms[static_cast<std::size_t>(b)].polygon, far) &&
            !overlaps_opening(ctx, o.segment)) {
          ++next_id;
          ctx.plan.openings.push_back(std::move(o));
          ++ctx.summary.openings;
          continue;
        }
      }
      // The rooms' walls do not face each other across the door: no passage we can state.
      const bool marked = mark_no_mount(ctx, back, f, -1.0 * f.across) | mark_no_mount(ctx, front, f, f.across);
      ctx.leave_out(p.where, std::string("the rooms' walls on either side do not face each other across it: "
                                         "no opening") +
                                 (marked ? ", its wall stretches are no_mount" : ""));
      continue;
    }
    if (door && back >= 0 && back == front) {
      ctx.leave_out(p.where, "a door inside one room (both sides are the same room): nothing to open");
      continue;
    }
    bool marked = false;
    if (back >= 0) marked = mark_no_mount(ctx, back, f, -1.0 * f.across) || marked;
    if (front >= 0 && front != back) marked = mark_no_mount(ctx, front, f, f.across) || marked;
    if (!marked) {
      ctx.leave_out(p.where, "no room wall runs along it: no no_mount stretch");
      continue;
    }
    door ? ++ctx.summary.doors_outside : ++ctx.summary.windows;
  }
}

}  // namespace sappo::sweethome::detail
