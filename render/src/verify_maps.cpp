// The verification pictures' entry points: option checks, colours, both pictures with one
// renderer.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "limits.hpp"
#include "verify_views.hpp"
#include "views.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::render {
namespace {

bool font_dir_ok(const std::string& dir, geometry::FieldError* error) {
  if (!dir.empty()) return true;
  *error = geometry::FieldError{"font_dir", "must name the directory holding DejaVuSans.ttf"};
  return false;
}

}  // namespace

bool counted(const TrackPoint& p) {
  return p.usable && std::isfinite(p.error_m) && std::isfinite(p.x) && std::isfinite(p.y);
}

ErrorSets error_sets(std::span<const TrackPoint> points) {
  ErrorSets out;
  for (const TrackPoint& p : points) {
    if (!counted(p)) continue;
    out.all.push_back(p.error_m);
    if (p.plan_localizable) out.localizable.push_back(p.error_m);
    if (p.plan_localizable && p.settled) out.settled.push_back(p.error_m);
  }
  for (auto* v : {&out.all, &out.localizable, &out.settled}) std::sort(v->begin(), v->end());
  return out;
}

double nearest_rank(const std::vector<double>& sorted, double p) {
  std::vector<double> copy = sorted;
  return coverage::percentile(copy, p);
}

double share_within(const std::vector<double>& sorted, double limit) {
  if (sorted.empty()) return 0.0;
  const auto n = std::upper_bound(sorted.begin(), sorted.end(), limit) - sorted.begin();
  return static_cast<double>(n) / static_cast<double>(sorted.size());
}

std::string cycles_text(std::size_t points, std::size_t log_cycles) {
  // A sample, evenly spread (sappo verify keeps every k-th cycle of a long log for them).
  if (log_cycles > points) return std::to_string(points) + " of the log's " + std::to_string(log_cycles) + " cycles";
  return std::to_string(points) + (points == 1 ? " cycle" : " cycles");
}

std::string mm_text(double metres) { return geometry::fixed(metres * 1000.0, 1) + " mm"; }

double sidecar_mm(double metres) { return std::round(metres * 1e6) / 1e3; }

Colour track_error_colour(double error_m, double error_max_m) {
  const Rgba c = palette::viridis(error_m / std::max(error_max_m, 1e-12));
  return {c.r, c.g, c.b};
}

CdfPalette cdf_palette() {
  // Okabe and Ito's colours, told apart by colour-blind readers and in grey.
  return {{0x00, 0x72, 0xB2}, {0xD5, 0x5E, 0x00}, {0x00, 0x9E, 0x73}};
}

bool TrackMapOptions::IsValid(geometry::FieldError* error) const {
  if (!detail::scale_ok(px_per_m, "px_per_m", error)) return false;
  if (!(std::isfinite(error_max_m) && error_max_m >= 0.001 && error_max_m <= 10.0)) {
    *error = geometry::FieldError{"error_max_m", "must be between 0.001 and 10"};
    return false;
  }
  return font_dir_ok(font_dir, error);
}

bool CdfOptions::IsValid(geometry::FieldError* error) const {
  if (width < 640 || width > detail::kMaxSide || height < 360 || height > detail::kMaxSide) {
    *error = geometry::FieldError{"width, height", "must be 640 to " + std::to_string(detail::kMaxSide) +
                                                       " by 360 to " + std::to_string(detail::kMaxSide) + " pixels"};
    return false;
  }
  if (!(error_max_m == 0.0 || (std::isfinite(error_max_m) && error_max_m >= 0.001 && error_max_m <= 100.0))) {
    *error = geometry::FieldError{"error_max_m", "must be 0 (automatic) or between 0.001 and 100"};
    return false;
  }
  return font_dir_ok(font_dir, error);
}

bool VerifyMapOptions::IsValid(geometry::FieldError* error) const {
  TrackMapOptions track;
  track.px_per_m = px_per_m;
  track.error_max_m = error_max_m;
  track.font_dir = font_dir;
  CdfOptions cdf;
  cdf.width = cdf_width;
  cdf.height = cdf_height;
  cdf.font_dir = font_dir;
  if (!track.IsValid(error)) return false;
  if (!cdf.IsValid(error)) {
    error->field = "cdf_" + error->field;  // "cdf_width, height"
    return false;
  }
  return true;
}

PlanMaps render_verify_maps(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                            const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                            std::span<const TrackPoint> points, const VerifyMapOptions& options) {
  PlanMaps out;
  if (geometry::FieldError why; !options.IsValid(&why)) {
    out.error = why.str();
    out.failure = RenderedMap::Failure::options;
    return out;
  }
  MapRenderer renderer;
  TrackMapOptions track;
  track.px_per_m = options.px_per_m;
  track.error_max_m = options.error_max_m;
  track.font_dir = options.font_dir;
  track.log_cycles = options.log_cycles;
  if (!out.add("track", render_track_map(renderer, scene, beacons, exact, grid, points, track))) return out;
  CdfOptions cdf;
  cdf.width = options.cdf_width;
  cdf.height = options.cdf_height;
  cdf.font_dir = options.font_dir;
  cdf.log_cycles = options.log_cycles;
  const std::string& name = scene.plan().name;
  cdf.title = (name.empty() ? std::string("Floor plan") : name) + ": share of fixes within an error of the truth";
  out.add("error_cdf", render_error_cdf(renderer, points, cdf));
  return out;
}

}  // namespace sappo::render
