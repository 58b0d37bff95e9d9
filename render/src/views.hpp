// What the top and the 3D view share: their inputs, labels, the floor colouring and the legend.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "painter.hpp"
#include "palette.hpp"
#include "sappo/render/maps.hpp"
#include "text.hpp"

namespace sappo::render {

// Large buffers kept from one map to the next: allocating them afresh each time costs more in
// page faults than filling them.
struct Scratch {
  std::vector<Rgba> floor;
  std::vector<Rgba> labels;
};

struct MapInputs {
  const coverage::Scene& scene;
  std::span<const geometry::Beacon> beacons;
  const coverage::ExactCoverage& exact;
  const coverage::CoverageGrid& grid;
  const coverage::CoverageReport& report;
  Scratch& scratch;
};

RenderedMap draw_top_view(RenderTarget& target, const Fonts& fonts, const MapInputs& in,
                          const MapOptions& options, int supersample);
RenderedMap draw_perspective_view(RenderTarget& target, const Fonts& fonts, const MapInputs& in,
                                  const MapOptions& options, int supersample);

// A map that could not be drawn.
RenderedMap failed(RenderedMap::Failure why, std::string error);

// The keys every sidecar starts with; each view adds its transform.
nlohmann::ordered_json sidecar_head(View view, Layer layer, int width, int height);

// Text drawn over a light halo, each piece remembered as a label box. Texts are composited on
// the CPU into one layer the size of the picture, which flush() draws over everything: one
// texture instead of one per text keeps llvmpipe from stopping to draw at every label.
class Labeller {
 public:
  // `layer` holds the composited texts (its storage is reused).
  Labeller(Painter& painter, const Fonts& fonts, std::vector<Rgba>& layer);
  static constexpr int kHalo = 2;

  // Top-left corner of the box (halo included) at (x, y).
  LabelBox draw(std::string_view text, int px, bool bold, int x, int y, LabelBox::Kind kind,
                Rgba colour = palette::text, int halo = kHalo);
  // Width and height draw() would take.
  std::pair<int, int> size(std::string_view text, int px, bool bold, int halo = kHalo) const;
  // Draws the texts so far over the picture.
  void flush();

  const Fonts& fonts() const { return fonts_; }
  std::vector<LabelBox> boxes;

 private:
  void composite(int x, int y, const TextBitmap& bitmap, Rgba colour);

  Painter& painter_;
  const Fonts& fonts_;
  std::vector<Rgba>& layer_;  // straight alpha, rows top first
  bool dirty_ = false;
};

// What the title says a layer shows.
std::string layer_caption(Layer layer);

// The floor at every sample of `samples` (RGBA, rows bottom first like the grid): each room out
// of the robot's reach, its navigable part by the layer (count: the exact k-level regions;
// hdop, error: the exact two-beacon region, inside it the HDOP interpolated between the grid's
// cell centres, or the grid cell's ambiguity), mirror ambiguity hatched with
// lines `hatch_period` samples apart and `hatch_width` wide (period 0: none), and `outside`
// beyond every room. A sample is inside a region when its centre is (coverage::rasterize), so
// that drawing one texel per sample of the supersampled picture, and box-filtering it, gives
// every boundary exact and anti-aliased.
void floor_texels(const MapInputs& in, Layer layer, const coverage::GridSpec& samples, int hatch_period,
                  int hatch_width, Rgba outside, std::vector<Rgba>& out);

// Hatching of the top view in output pixels: the gap between lines along x + y, and their width.
inline constexpr double kHatchPx = 7.0;
inline constexpr double kHatchWidthPx = 1.4;

using palette::kHdopFloor;

struct LegendSpec {
  Layer layer = Layer::count;
  double hdop_max = 2.5;
  double sigma_mm = 8.6;       // expected error per unit HDOP
  double blind_radius_m = 0.93;  // 0 when the beacons' differ
  double ceiling_m = 2.5;
  double arc_deg = 90.0;         // 0 when the beacons' differ
  bool plan_items = true;      // walls, doors, obstacles, beacons
};

// Draws the legend with its top-left corner at (x, y) and returns its height; with no painter
// and labeller it only measures.
int legend(Painter* painter, Labeller* labeller, const Fonts& fonts, const LegendSpec& spec, int x, int y);
inline constexpr int kLegendWidth = 250;

// Area centroid of a ring (its first vertex when degenerate).
Vec2 ring_centroid(const geometry::Ring& ring);

// Points of an arc (radians, counter-clockwise in the plane of `centre`), ends included.
std::vector<Vec2> arc_points(Vec2 centre, double radius, double start, double sweep,
                             double max_step = 0.05);
// A polyline cut into dashes.
std::vector<std::vector<Vec2>> dashes(std::span<const Vec2> points, double dash, double gap);

}  // namespace sappo::render
