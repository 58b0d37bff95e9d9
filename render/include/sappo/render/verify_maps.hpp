// Pictures of a verification (`sappo verify --truth`, docs/render.md "Verification pictures"):
// where the robot's fixes fell and how far from the truth, and the error's distribution.
//
// The track map is a top view of the floor plan (the coverage maps' drawing: walls, doors,
// obstacles, beacons, room names, scale bar) over the count layer faded, with the true path as
// a thin dark line and every usable fix as a dot coloured by its error. The CDF plot gives the
// share of fixes within each error, for all usable fixes, for those where the plan calls the
// true position localizable, and for the settled ones among those.
//
// The inputs are plain values, so that this library needs nothing from the one that replays
// logs (firmware_config): the caller turns its records into TrackPoints.
#pragma once

#include "sappo/geometry/result.hpp"

#include <span>
#include <string>
#include <vector>

#include "sappo/render/maps.hpp"

namespace sappo::render {

// One localization cycle of the log, with the truth at its time.
struct TrackPoint {
  double t_s = 0.0;
  double x = 0.0, y = 0.0;  // the fix, when usable
  bool usable = false;      // the core gave a position (kOk or kNotConverged)
  double error_m = 0.0;     // distance from the truth; NaN when unknown (such a fix is not drawn)
  double truth_x = 0.0, truth_y = 0.0;
  bool plan_localizable = false;  // the plan calls the true position localizable
  bool settled = false;           // every reading the fix used had its range filter warmed up
};

// The colour of a fix of error `error_m` on a track map whose scale ends at `error_max_m`:
// viridis from 0 (dark blue-violet) to error_max_m (yellow), clamped beyond.
Colour track_error_colour(double error_m, double error_max_m);

struct TrackMapOptions {
  double px_per_m = 50.0;
  double error_max_m = 0.05;  // the colour scale's end: "≥ 50 mm" in the legend
  std::string title;          // empty: "<floor plan name>: fixes coloured by error against the truth"
  // When `points` are a sample of a longer log (every k-th cycle), the log's cycles: the
  // pictures say so. 0: the points are every cycle.
  std::size_t log_cycles = 0;
  std::string font_dir = kDefaultFontDir;
  bool IsValid(geometry::FieldError* error) const;
};

struct CdfOptions {
  int width = 900;
  int height = 540;
  // The error axis runs from 0 to this; 0 picks a round value at or above the p99 of the fixes
  // the plan localizes (of all fixes when there are none), 25 mm to 1 m.
  double error_max_m = 0.0;
  std::string title;  // empty: "Error against the truth"
  // When `points` are a sample of a longer log (every k-th cycle), the log's cycles: the
  // pictures say so. 0: the points are every cycle.
  std::size_t log_cycles = 0;
  std::string font_dir = kDefaultFontDir;
  bool IsValid(geometry::FieldError* error) const;
};

// The curve colours of the CDF plot: all usable fixes, where the plan localizes, settled.
struct CdfPalette {
  Colour all, localizable, settled;
};
CdfPalette cdf_palette();

// Track maps with no usable fix still draw the floor plan and the true path, and say "No
// usable fixes" in the subtitle; a CDF plot with none draws its axes with that message. Both
// are then marked in the sidecar by "fixes": 0.
RenderedMap render_track_map(MapRenderer& renderer, const coverage::Scene& scene,
                             std::span<const geometry::Beacon> beacons, const coverage::ExactCoverage& exact,
                             const coverage::CoverageGrid& grid, std::span<const TrackPoint> points,
                             const TrackMapOptions& options = {});
RenderedMap render_error_cdf(MapRenderer& renderer, std::span<const TrackPoint> points, const CdfOptions& options = {});

struct VerifyMapOptions {
  double px_per_m = 50.0;
  double error_max_m = 0.05;
  int cdf_width = 900;
  int cdf_height = 540;
  std::string font_dir = kDefaultFontDir;
  // When `points` are a sample of a longer log (every k-th cycle), the log's cycles: the
  // pictures say so. 0: the points are every cycle.
  std::size_t log_cycles = 0;

  bool IsValid(geometry::FieldError* error) const;
};

// track.png, track.json, error_cdf.png and error_cdf.json, drawn with one renderer; titles
// name the floor plan. Nothing is written to disk.
PlanMaps render_verify_maps(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                            const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                            std::span<const TrackPoint> points, const VerifyMapOptions& options = {});

}  // namespace sappo::render
