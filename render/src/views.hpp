// What the top and the 3D view share: their inputs, labels, the floor colouring and the legend.
#pragma once

#include <functional>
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

// World metres to a top view's output pixels (SPEC §9): column c0 + x·s, row r0 − y·s.
struct ToPixels {
  double s = 50.0;
  double c0 = 0.0;
  double r0 = 0.0;
  Vec2 operator()(Vec2 p) const { return {c0 + p.x * s, r0 - p.y * s}; }
};

class Labeller;

// What a picture other than a coverage map adds to the top view (the verification track,
// verify_maps.cpp): the floor plan stays the same drawing, so the two cannot drift apart.
struct TopOverlay {
  std::string title;  // replace the layer's title and subtitle
  std::string subtitle;
  // The floor mixed this far towards white (0 keeps it), so that what is drawn over it stands
  // out; the legend's floor swatches are faded alike.
  double floor_fade = 0.0;
  // Draws over the floor plan, after the beacons and under the labels, clipped to the map.
  std::function<void(Painter&, const ToPixels&)> draw;
  // A legend block above the floor's (the legend() protocol: draws when given a painter and a
  // labeller, else only measures; returns its height).
  std::function<int(Painter*, Labeller*, const Fonts&, int x, int y)> legend_head;
  // Keys added to, or replaced in, the sidecar.
  std::function<void(nlohmann::ordered_json&)> sidecar;
};

RenderedMap draw_top_view(RenderTarget& target, const Fonts& fonts, const MapInputs& in, const MapOptions& options,
                          int supersample, const TopOverlay* overlay = nullptr);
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
  // The same turned a quarter counter-clockwise, reading upwards (an axis caption); (x, y) is
  // the top-left corner of the turned box.
  LabelBox draw_up(std::string_view text, int px, bool bold, int x, int y, LabelBox::Kind kind,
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

// A leader line from `tie.first`, at what a label names, to `tie.second`, on the label's box,
// with a dot at the first end; `box` remembers it.
void draw_leader(Painter& painter, LabelBox& box, const std::pair<Vec2, Vec2>& tie, Rgba colour);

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
  double sigma_mm = 8.6;         // expected error per unit HDOP
  double blind_radius_m = 0.93;  // 0 when the beacons' differ
  bool blind_zones = true;       // false when no beacon has one (the beam model's defaults)
  bool routes = false;           // circulation routes are drawn
  double ceiling_m = 2.5;
  double arc_deg = 90.0;    // 0 when the beacons' differ
  bool plan_items = true;   // walls, doors, obstacles, beacons
  double floor_fade = 0.0;  // floor swatches mixed this far towards white (TopOverlay)
  // Drawn first, above the floor's block (TopOverlay::legend_head).
  std::function<int(Painter*, Labeller*, const Fonts&, int x, int y)> head;
};

// A horizontal colour bar with ticks under it, kColourBarW wide: value lo at its left end, hi at
// its right, coloured by colour((v − lo) / (hi − lo)).
struct ColourBar {
  double lo = 0.0, hi = 1.0;
  std::function<Rgba(double t)> colour;
  double fade = 0.0;        // mixed towards white, like a faded floor
  std::string last_prefix;  // before the last tick's label when it is hi, e.g. "≥ "
};
inline constexpr int kColourBarW = 200, kColourBarH = 14;
// Draws it with its top-left corner at (x, y) and returns its height with the tick labels; with
// no painter and labeller it only measures.
int colour_bar(Painter* painter, Labeller* labeller, const Fonts& fonts, int x, int y, const ColourBar& bar);

// The legend's layout: bold headers, and rows of a swatch with its caption, top to bottom from
// (x, y). With no painter and labeller it only counts the height.
class LegendRows {
 public:
  static constexpr int kText = 12, kRow = 21, kSwatchW = 26, kSwatchH = 13;
  LegendRows(Painter* painter, Labeller* labeller, const Fonts& fonts, int x, int y);
  bool drawing() const { return painter_ != nullptr && labeller_ != nullptr; }
  int y() const { return y_; }  // top of the next row
  void skip(int px) { y_ += px; }
  void header(const std::string& text);
  // A swatch drawn by paint(x0, y0, x1, y1), called only when drawing, then its caption.
  void row(const std::string& caption, const std::function<void(double, double, double, double)>& paint);

 private:
  Painter* painter_;
  Labeller* labeller_;
  const Fonts& fonts_;
  int x_, y_;
};

// Draws the legend with its top-left corner at (x, y) and returns its height; with no painter
// and labeller it only measures.
int legend(Painter* painter, Labeller* labeller, const Fonts& fonts, const LegendSpec& spec, int x, int y);
inline constexpr int kLegendWidth = 250;

// `c` mixed towards white by `fade` in [0, 1], in integers so that every run gives the same
// bytes.
Rgba faded(Rgba c, double fade);

// Round tick values across [lo, hi], at most about `most` of them; `decimals` to print them.
std::vector<double> ticks(double lo, double hi, int* decimals, double most = 7.0);
std::string format_number(double v, int decimals);
std::vector<Vec2> rect(double x0, double y0, double x1, double y1);

// The GL context, fonts and buffers a MapRenderer keeps, for the other pictures drawn with
// them (verify_maps.cpp).
struct RendererAccess {
  struct Parts {
    RenderTarget* target = nullptr;
    const Fonts* fonts = nullptr;
    Scratch* scratch = nullptr;
  };
  // Loads the fonts from `font_dir` and opens the context on first use; on failure the parts
  // are null and `failure` says why.
  static Parts ready(MapRenderer& renderer, const std::string& font_dir, RenderedMap::Failure* failure,
                     std::string* error);
  // MapRenderer::render, with `overlay` (if any) drawn into a top view. `report` is
  // summarize(scene, exact, grid, beacons.size()) when the caller has it (a plan's many maps
  // share one), else null and computed here.
  static RenderedMap render(MapRenderer& renderer, const coverage::Scene& scene,
                            std::span<const geometry::Beacon> beacons, const coverage::ExactCoverage& exact,
                            const coverage::CoverageGrid& grid, const MapOptions& options, const TopOverlay* overlay,
                            const coverage::CoverageReport* report = nullptr);
};

// Area centroid of a ring (its first vertex when degenerate).
Vec2 ring_centroid(const geometry::Ring& ring);

// Points of an arc (radians, counter-clockwise in the plane of `centre`), ends included.
std::vector<Vec2> arc_points(Vec2 centre, double radius, double start, double sweep, double max_step = 0.05);
// A polyline cut into dashes.
std::vector<std::vector<Vec2>> dashes(std::span<const Vec2> points, double dash, double gap);

}  // namespace sappo::render
