// The track map: the top view's floor plan over the count layer faded, the true path as a thin
// dark line, and every usable fix as a dot coloured by its error against the truth.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_set>

#include "verify_views.hpp"
#include "views.hpp"

namespace sappo::render {
namespace {

using geometry::kPi;

constexpr double kFloorFade = 0.6;  // the count layer stays legible but gives way to the dots
constexpr double kDotPx = 3.0;      // fix radius: a pixel holding the fix is wholly inside
constexpr double kRimPx = 0.8;      // a darker rim parts dots that overlap
constexpr double kPathPx = 1.4;
constexpr double kThinPx = 0.25;    // path vertices closer than this to the last are dropped
constexpr double kStationPx = 5.5;  // ring where the robot stood still, around its dots
constexpr Rgba kPath{0x1A, 0x1A, 0x1A};
// Where the log says nothing about the way between two places no line joins them: after a
// pause in the cycles longer than this (a grid path's drive between stations, lost cycles),
// or a move faster than any robot (the core gates at 1 m/s by default).
constexpr double kGapS = 1.0;
constexpr double kJumpMps = 3.0;
constexpr double kStillM = 0.01;  // a piece of path within this is a place the robot stood
constexpr int kDiscSides = 20;

// The truth at the cycles' times as pieces of polyline, broken where time goes back (the next
// robot of the log), pauses or the truth jumps; repeated positions dropped.
std::vector<std::vector<Vec2>> truth_pieces(std::span<const TrackPoint> points) {
  std::vector<std::vector<Vec2>> pieces;
  double last_t = 0.0;
  for (const TrackPoint& p : points) {
    if (!std::isfinite(p.truth_x) || !std::isfinite(p.truth_y)) continue;
    const Vec2 at{p.truth_x, p.truth_y};
    if (!pieces.empty()) {
      const Vec2 last = pieces.back().back();
      const double d = geometry::distance(at, last), dt = p.t_s - last_t;
      const bool jump = dt < 0.0 || dt > kGapS || (d > 1e-9 && (dt <= 0.0 || d / dt > kJumpMps));
      if (jump) pieces.emplace_back();
      if (jump || d > 1e-6) pieces.back().push_back(at);
    } else {
      pieces.push_back({at});
    }
    last_t = p.t_s;
  }
  return pieces;
}

bool still(const std::vector<Vec2>& piece) {
  return std::all_of(piece.begin(), piece.end(),
                     [&](Vec2 q) { return geometry::distance(q, piece.front()) <= kStillM; });
}

// A disc as a fan of triangles: convex, so GL fills it exactly without the stencil, and all
// dots go in one call in the order given.
void disc(std::vector<Vertex>& out, Vec2 c, double r, Rgba colour) {
  auto at = [&](int i) {
    const double a = 2.0 * kPi * i / kDiscSides;
    return Vertex{static_cast<float>(c.x + r * std::cos(a)), static_cast<float>(c.y + r * std::sin(a)), 0.f, colour};
  };
  const Vertex centre{static_cast<float>(c.x), static_cast<float>(c.y), 0.f, colour};
  for (int i = 0; i < kDiscSides; ++i) {
    out.push_back(centre);
    out.push_back(at(i));
    out.push_back(at(i + 1));
  }
}

Rgba fix_colour(double error_m, double error_max_m) {
  const Colour c = track_error_colour(error_m, error_max_m);
  return {c.r, c.g, c.b};
}

void draw_ring(Painter& p, Vec2 c) { p.stroke(arc_points(c, kStationPx, 0.0, 2.0 * kPi, 0.2), 1.2, kPath, true); }

// The subtitle: how many fixes and their median and p99, also where the plan localizes when
// that is not all of them.
std::string track_subtitle(const ErrorSets& errors, const std::string& cycles) {
  if (errors.all.empty()) return "No usable fixes in the " + cycles + ": nothing to colour; the line is the true path.";
  std::string subtitle =
      std::to_string(errors.all.size()) + (errors.all.size() == 1 ? " usable fix" : " usable fixes") + " in " + cycles +
      ": error median " + mm_text(nearest_rank(errors.all, 50.0)) + ", p99 " + mm_text(nearest_rank(errors.all, 99.0));
  if (!errors.localizable.empty() && errors.localizable.size() != errors.all.size()) {
    subtitle += "; where the plan localizes, median " + mm_text(nearest_rank(errors.localizable, 50.0)) + ", p99 " +
                mm_text(nearest_rank(errors.localizable, 99.0));
  }
  return subtitle + ".";
}

// The fixes to draw, in drawing order: worst on top, as the fixes to look at must not hide
// under good ones. Worst first, a dot is drawn unless a worse one already sits within half its
// radius (on a grid of that size): it would hide most of it. A million fixes on a small floor
// then cost what the picture can show, not what the log holds.
std::vector<std::size_t> dots_shown(std::span<const TrackPoint> points, double px_per_m) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (counted(points[i])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return points[a].error_m < points[b].error_m; });
  std::vector<std::size_t> shown;
  const double cell_m = kDotPx / 2.0 / px_per_m;
  std::unordered_set<std::uint64_t> taken;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const auto cx = static_cast<std::int64_t>(std::floor(points[*it].x / cell_m));
    const auto cy = static_cast<std::int64_t>(std::floor(points[*it].y / cell_m));
    const std::uint64_t key = (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
    if (taken.insert(key).second) shown.push_back(*it);
  }
  std::reverse(shown.begin(), shown.end());
  return shown;
}

// Over the floor plan: the true path (a ring where the robot stood still), then the dots of
// the fixes `shown`, each with a darker rim.
void draw_track(Painter& p, const ToPixels& to, const std::vector<std::vector<Vec2>>& pieces,
                std::span<const TrackPoint> points, const std::vector<std::size_t>& shown, double error_max) {
  for (const auto& piece : pieces) {
    if (still(piece)) {
      draw_ring(p, to(piece.front()));
      continue;
    }
    // A long log puts many truth rows in one pixel: keep a vertex a quarter pixel from the
    // last one kept (and the last), which draws the same line.
    std::vector<Vec2> line;
    line.reserve(piece.size());
    for (std::size_t k = 0; k < piece.size(); ++k) {
      const Vec2 q = to(piece[k]);
      if (!line.empty() && k + 1 < piece.size() && geometry::distance(q, line.back()) < kThinPx) continue;
      line.push_back(q);
    }
    p.stroke(line, kPathPx, kPath);
  }
  std::vector<Vertex> dots;
  dots.reserve(shown.size() * 2 * 3 * kDiscSides);  // a rim and a dot per fix
  for (const std::size_t i : shown) {
    const Vec2 at = to({points[i].x, points[i].y});
    const Rgba c = fix_colour(points[i].error_m, error_max);
    disc(dots, at, kDotPx + kRimPx, palette::shaded(c, 0.55));
    disc(dots, at, kDotPx, c);
  }
  p.triangles(dots);
}

// The legend's block above the floor's (the legend() protocol: draws when given a painter and
// a labeller, else only measures; returns its height): the error's colour bar, a fix, the path
// and, when there are any, the places the robot stood still.
int track_legend(Painter* p, Labeller* l, const Fonts& fonts, int x, int y, double error_max, bool stations) {
  LegendRows rows(p, l, fonts, x, y);
  rows.header("Error against the truth (mm)");
  ColourBar bar;
  bar.lo = 0.0;
  bar.hi = error_max * 1000.0;
  bar.colour = [](double t) { return palette::viridis(t); };
  bar.last_prefix = "\u2265 ";
  rows.skip(colour_bar(p, l, fonts, x, rows.y(), bar) + 8);
  rows.row("a usable fix, where the core put it", [&](double x0, double y0, double x1, double y1) {
    const Vec2 c{(x0 + x1) / 2, (y0 + y1) / 2};
    std::vector<Vertex> v;
    for (const double e : {-0.6, 0.0, 0.6}) {
      const Vec2 at = c + Vec2{e * 10.0, 0.0};
      const Rgba colour = fix_colour((e + 0.6) / 1.2 * error_max, error_max);
      disc(v, at, kDotPx + kRimPx, palette::shaded(colour, 0.55));
      disc(v, at, kDotPx, colour);
    }
    p->triangles(v);
  });
  rows.row("the true path", [&](double x0, double y0, double x1, double y1) {
    const double m = (y0 + y1) / 2;
    p->stroke(std::vector<Vec2>{{x0, m + 3}, {(x0 + x1) / 2, m - 3}, {x1, m + 1}}, kPathPx, kPath);
  });
  if (stations) {
    rows.row("where the robot stood still", [&](double x0, double y0, double x1, double y1) {
      draw_ring(*p, {(x0 + x1) / 2, (y0 + y1) / 2});
    });
  }
  rows.skip(10);
  return rows.y() - y;
}

// What the track map's sidecar adds to the top view's: the layer, the scale, the fixes counted
// and drawn, their median and p99 (null without fixes: no statistic, rather than a number that
// means none).
void track_sidecar(nlohmann::ordered_json& j, const ErrorSets& errors, const TrackMapOptions& options,
                   std::size_t cycles, std::size_t dots_drawn) {
  j["layer"] = "track";
  j["floor"] = "count";
  j["floor_fade"] = kFloorFade;
  j["error_max_mm"] = sidecar_mm(options.error_max_m);
  j["cycles"] = cycles;
  if (options.log_cycles > cycles) j["log_cycles"] = options.log_cycles;
  j["fixes"] = errors.all.size();
  j["dots_drawn"] = dots_drawn;  // fewer than fixes where worse ones cover them
  auto statistic = [&](double p) {
    return errors.all.empty() ? nlohmann::ordered_json()
                              : nlohmann::ordered_json(sidecar_mm(nearest_rank(errors.all, p)));
  };
  j["median_mm"] = statistic(50.0);
  j["p99_mm"] = statistic(99.0);
}

}  // namespace

RenderedMap render_track_map(MapRenderer& renderer, const coverage::Scene& scene,
                             std::span<const geometry::Beacon> beacons, const coverage::ExactCoverage& exact,
                             const coverage::CoverageGrid& grid, std::span<const TrackPoint> points,
                             const TrackMapOptions& options) {
  if (geometry::FieldError why; !options.IsValid(&why)) return failed(RenderedMap::Failure::options, why.str());
  const ErrorSets errors = error_sets(points);
  const auto pieces = truth_pieces(points);
  const bool stations = std::any_of(pieces.begin(), pieces.end(), still);
  const std::vector<std::size_t> shown = dots_shown(points, options.px_per_m);
  const double error_max = options.error_max_m;

  // The top view's drawing of the floor plan, with the track over it.
  TopOverlay overlay;
  const std::string& name = scene.plan().name;
  overlay.title = !options.title.empty() ? options.title
                                         : (name.empty() ? std::string("Floor plan") : name) +
                                               ": fixes coloured by error against the truth";
  overlay.subtitle = track_subtitle(errors, cycles_text(points.size(), options.log_cycles));
  overlay.floor_fade = kFloorFade;
  overlay.draw = [&](Painter& p, const ToPixels& to) { draw_track(p, to, pieces, points, shown, error_max); };
  overlay.legend_head = [&](Painter* p, Labeller* l, const Fonts& fonts, int x, int y) {
    return track_legend(p, l, fonts, x, y, error_max, stations);
  };
  overlay.sidecar = [&](nlohmann::ordered_json& j) { track_sidecar(j, errors, options, points.size(), shown.size()); };
  MapOptions map;
  map.layer = Layer::count;
  map.px_per_m = options.px_per_m;
  map.font_dir = options.font_dir;
  return RendererAccess::render(renderer, scene, beacons, exact, grid, map, &overlay);
}

}  // namespace sappo::render
