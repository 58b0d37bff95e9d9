// The error's cumulative distribution: the share of fixes within each error of the truth, for
// all usable fixes, where the plan localizes, and the settled ones among those; a plot with
// axes, grid, the 1 cm and 2 cm marks the tool reports, and a legend on the right.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "plot.hpp"
#include "verify_views.hpp"
#include "views.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::render {
namespace {

using detail::kPlotPad;
using detail::PlotFrame;
using nlohmann::ordered_json;
constexpr int kPad = kPlotPad;
constexpr int kNotePx = 11;
constexpr int kLegendW = 300;
constexpr int kSupersample = 3;
constexpr double kCurvePx = 2.0;
constexpr Rgba kMarker{0x55, 0x55, 0x55};
constexpr double kMarkersM[] = {0.010, 0.020};

Rgba rgba(Colour c) { return {c.r, c.g, c.b}; }

std::string percent_text(double share) { return geometry::percent(share, 1); }

// A round error axis covering the p99 of the fixes the plan localizes (of all when none) with
// a little room, so that the curves reach their top inside the plot; but at most twice their
// p90, so that a few fixes metres off (a mirror solution) do not squash the curves into the
// left edge: the legend says what share lies beyond. At least 25 mm, so that the 1 cm and 2 cm
// marks are always on it.
double auto_error_max(const ErrorSets& e) {
  const auto& basis = !e.localizable.empty() ? e.localizable : e.all;
  const double want = basis.empty() ? 0.0 : 1.1 * std::min(nearest_rank(basis, 99.0), 2.0 * nearest_rank(basis, 90.0));
  for (const double v : {0.025, 0.03, 0.04, 0.05, 0.06, 0.08, 0.1, 0.12, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.8}) {
    if (v >= want) return v;
  }
  return 1.0;
}

struct Curve {
  const char* name;   // in the sidecar
  const char* label;  // in the legend, as `sappo verify` words it
  const std::vector<double>* errors;
  Rgba colour;
  bool dashed;
};

// "1200 usable fixes in 1500 cycles: 80.0 % within 1 cm, ...", as `sappo verify` words it.
std::string cdf_subtitle(const ErrorSets& errors, const std::string& cycles) {
  if (errors.all.empty()) return "No usable fixes in the " + cycles + ".";
  return std::to_string(errors.all.size()) + (errors.all.size() == 1 ? " usable fix" : " usable fixes") + " in " +
         cycles + ": " + percent_text(share_within(errors.all, 0.010)) + " within 1 cm, " +
         percent_text(share_within(errors.all, 0.020)) + " within 2 cm; median " +
         mm_text(nearest_rank(errors.all, 50.0)) + ", p99 " + mm_text(nearest_rank(errors.all, 99.0)) + ".";
}

// The axis's end as the legend names it: "40 mm", "12.3 mm".
std::string axis_end_text(double x_max) {
  const double x_max_mm = x_max * 1000.0;
  return format_number(x_max_mm, x_max_mm == std::round(x_max_mm) ? 0 : 1) + " mm";
}

// A curve's line, or its swatch in the legend: the settled fixes' dashed.
void stroke_curve(Painter& p, const std::vector<Vec2>& line, const Curve& curve) {
  if (curve.dashed) {
    for (const auto& d : dashes(line, 7.0, 4.0)) p.stroke(d, kCurvePx, curve.colour);
  } else {
    p.stroke(line, kCurvePx, curve.colour);
  }
}

// The grid, the axes and, between them, the dashed 1 cm and 2 cm marks that lie on the axis;
// returns those marks, in metres.
std::vector<double> draw_axes(Painter& p, Labeller& labels, const Fonts& fonts, const PlotFrame& frame, int height,
                              double x_max) {
  int decimals = 0;
  const std::vector<double> x_ticks = ticks(0.0, x_max * 1000.0, &decimals, 10.0);
  std::vector<double> markers;
  const double T = frame.top, B = frame.bottom;
  detail::draw_plot_axes(p, labels, fonts, frame, height, x_ticks, decimals, "error against the truth (mm)",
                         "share of fixes (%)", [&] {
                           for (const double m : kMarkersM) {
                             if (m > x_max) continue;
                             markers.push_back(m);
                             const double c = frame.at(m * 1000.0, 0.0).x;
                             for (const auto& d : dashes(std::vector<Vec2>{{c, B}, {c, T}}, 6.0, 4.0))
                               p.stroke(d, 1.2, kMarker);
                           }
                         });
  return markers;
}

// The marks' names above the plot, where no curve runs under them; centred on their lines
// when there is room, else 1 cm's left of its line and 2 cm's right of its own. `marks` is how
// many of the two are on the axis (the 1 cm one always is when any is).
void draw_mark_names(Labeller& labels, const Fonts& fonts, const PlotFrame& frame, std::size_t marks) {
  if (marks == 0) return;
  const int h = fonts.height(kNotePx, false);
  const int w1 = labels.size("1 cm", kNotePx, false, 0).first, w2 = labels.size("2 cm", kNotePx, false, 0).first;
  const int c1 = static_cast<int>(std::lround(frame.at(10.0, 0.0).x));
  const int c2 = static_cast<int>(std::lround(frame.at(20.0, 0.0).x));
  const bool apart = c2 - c1 >= (w1 + w2) / 2 + 6;
  labels.draw("1 cm", kNotePx, false, apart ? c1 - w1 / 2 : c1 - w1 - 2, frame.top - h - 2, LabelBox::Kind::legend,
              kMarker, 0);
  if (marks > 1) {
    labels.draw("2 cm", kNotePx, false, apart ? c2 - w2 / 2 : c2 + 2, frame.top - h - 2, LabelBox::Kind::legend,
                kMarker, 0);
  }
}

// Draws one curve, the share within each error with one sample per pixel column, and returns
// what the sidecar says of it: its statistics and those samples as (error mm, share %).
ordered_json draw_curve(Painter& p, const PlotFrame& frame, const Curve& curve, double x_max) {
  const std::vector<double>& e = *curve.errors;
  ordered_json j;
  j["name"] = curve.name;
  j["label"] = curve.label;
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02X%02X%02X", curve.colour.r, curve.colour.g, curve.colour.b);
  j["colour"] = hex;
  j["fixes"] = e.size();
  ordered_json samples = ordered_json::array();
  if (!e.empty()) {
    j["median_mm"] = sidecar_mm(nearest_rank(e, 50.0));
    j["p99_mm"] = sidecar_mm(nearest_rank(e, 99.0));
    j["within_10mm_percent"] = std::round(share_within(e, 0.010) * 1e5) / 1e3;
    j["within_20mm_percent"] = std::round(share_within(e, 0.020) * 1e5) / 1e3;
    j["beyond_range_percent"] = std::round((1.0 - share_within(e, x_max)) * 1e5) / 1e3;
    const int plot_w = frame.right - frame.left;
    std::vector<Vec2> line;
    line.reserve(static_cast<std::size_t>(plot_w) + 1);
    for (int k = 0; k <= plot_w; ++k) {
      const double x_m = x_max * k / plot_w;
      const double share = 100.0 * share_within(e, x_m);
      line.push_back(frame.at(x_m * 1000.0, share));
      samples.push_back({std::round(x_m * 1e6) / 1e3, std::round(share * 1e3) / 1e3});
    }
    stroke_curve(p, line, curve);
  }
  j["points"] = std::move(samples);
  return j;
}

// The legend's notes under a curve's row: its fixes, median and p99, shares within the marks,
// and what lies beyond the axis (only when something does).
std::vector<std::string> curve_notes(const std::vector<double>& e, double x_max) {
  if (e.empty()) return {"no fixes"};
  std::vector<std::string> notes;
  notes.push_back(std::to_string(e.size()) + (e.size() == 1 ? " fix" : " fixes") + ": median " +
                  mm_text(nearest_rank(e, 50.0)) + ", p99 " + mm_text(nearest_rank(e, 99.0)));
  notes.push_back(percent_text(share_within(e, 0.010)) + " within 1 cm, " + percent_text(share_within(e, 0.020)) +
                  " within 2 cm");
  const double beyond = 1.0 - share_within(e, x_max);
  if (beyond > 0.0) notes.push_back(percent_text(beyond) + " beyond the axis (" + axis_end_text(x_max) + ")");
  return notes;
}

// The legend, top-left at (x, y): each curve's swatch and label with its notes, then the marks.
void draw_legend(Painter& p, Labeller& labels, const Fonts& fonts, int x, int y, std::span<const Curve> curves,
                 double x_max) {
  LegendRows rows(&p, &labels, fonts, x, y);
  rows.header("Share of fixes within an error");
  for (const Curve& curve : curves) {
    rows.row(curve.label, [&](double x0, double y0, double x1, double y1) {
      const double m = (y0 + y1) / 2;
      stroke_curve(p, std::vector<Vec2>{{x0, m}, {x1, m}}, curve);
    });
    rows.skip(-3);
    for (const auto& note : curve_notes(*curve.errors, x_max)) {
      labels.draw(note, kNotePx, false, x + LegendRows::kSwatchW + 8, rows.y(), LabelBox::Kind::legend,
                  palette::faint_text, 0);
      rows.skip(fonts.height(kNotePx, false) + 1);
    }
    rows.skip(8);
  }
  rows.row("1 cm and 2 cm", [&](double x0, double y0, double x1, double y1) {
    const double c = (x0 + x1) / 2;
    for (const auto& d : dashes(std::vector<Vec2>{{c, y1 + 2}, {c, y0 - 2}}, 6.0, 4.0)) p.stroke(d, 1.2, kMarker);
  });
}

// `j` as j.dump(2) writes it, except that the value of every member named `one_line` is
// written on one line: a curve's hundreds of points one per line would bury the rest. Only
// structure puts a line break in the text (dump escapes those inside strings), so that the
// result is dump(2)'s byte for byte wherever no such member is.
void dump_indented(std::string& out, const ordered_json& j, int depth, std::string_view one_line) {
  if (!j.is_structured() || j.empty()) {
    out += j.dump();
    return;
  }
  const bool object = j.is_object();
  out += object ? "{\n" : "[\n";
  std::size_t k = 0;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out.append(static_cast<std::size_t>(2 * (depth + 1)), ' ');
    if (object) out += ordered_json(it.key()).dump() + ": ";
    if (object && it.key() == one_line)
      out += it.value().dump();
    else
      dump_indented(out, it.value(), depth + 1, one_line);
    out += ++k < j.size() ? ",\n" : "\n";
  }
  out.append(static_cast<std::size_t>(2 * depth), ' ');
  out += object ? '}' : ']';
}

// The sidecar: where the plot lies, its axis, the marks drawn, the cycles and fixes counted,
// and the curves (`curves`, from draw_curve), indented as the maps' sidecars.
std::string cdf_sidecar(const Image& image, const PlotFrame& frame, double x_max, const std::vector<double>& markers,
                        std::size_t cycles, std::size_t log_cycles, std::size_t fixes, ordered_json curves) {
  ordered_json j = detail::plot_sidecar("error_cdf", image, frame);
  j["x_range_mm"] = {0.0, sidecar_mm(x_max)};
  ordered_json marks = ordered_json::array();
  for (const double m : markers) marks.push_back(sidecar_mm(m));
  j["markers_mm"] = std::move(marks);
  j["cycles"] = cycles;
  if (log_cycles > cycles) j["log_cycles"] = log_cycles;
  j["fixes"] = fixes;
  j["curves"] = std::move(curves);
  std::string text;
  dump_indented(text, j, 0, "points");
  return text + "\n";
}

}  // namespace

RenderedMap render_error_cdf(MapRenderer& renderer, std::span<const TrackPoint> points, const CdfOptions& options) {
  using Failure = RenderedMap::Failure;
  if (geometry::FieldError why; !options.IsValid(&why)) return failed(Failure::options, why.str());
  std::string error;
  Failure why = Failure::none;
  const RendererAccess::Parts parts = RendererAccess::ready(renderer, options.font_dir, &why, &error);
  if (why != Failure::none) return failed(why, error);
  const Fonts& fonts = *parts.fonts;

  const ErrorSets errors = error_sets(points);
  const CdfPalette colours = cdf_palette();
  const Curve curves[] = {
      {"all", "all usable fixes", &errors.all, rgba(colours.all), false},
      {"localizable", "where the plan localizes", &errors.localizable, rgba(colours.localizable), false},
      {"settled", "of those, settled", &errors.settled, rgba(colours.settled), true}};
  const double x_max = options.error_max_m > 0.0 ? options.error_max_m : auto_error_max(errors);
  const std::string title = options.title.empty() ? std::string("Error against the truth") : options.title;
  const std::string subtitle = cdf_subtitle(errors, cycles_text(points.size(), options.log_cycles));

  // Layout, in whole output pixels; CdfOptions' smallest size leaves a plot of 230 x 200.
  const int W = options.width, H = options.height;
  const PlotFrame frame = detail::plot_frame(fonts, W, H, kLegendW, fonts.height(kNotePx, false) + 4, 0.0,
                                             x_max * 1000.0);  // the marks' names above it
  const int plot_w = frame.right - frame.left, plot_h = frame.bottom - frame.top;

  Painter p(*parts.target, W, H, kSupersample);
  if (!p.ok()) return failed(Failure::backend, p.error());
  Labeller labels(p, fonts, parts.scratch->labels);
  p.clear(palette::background);
  const std::vector<double> markers = draw_axes(p, labels, fonts, frame, H, x_max);
  draw_mark_names(labels, fonts, frame, markers.size());
  // The curves, clipped to the plot with room for their width.
  ordered_json sidecar_curves = ordered_json::array();
  p.clip(frame.left - 2, frame.top - 2, plot_w + 4, plot_h + 4);
  for (const Curve& curve : curves) sidecar_curves.push_back(draw_curve(p, frame, curve, x_max));
  p.unclip();
  if (errors.all.empty()) {
    const std::string text = "No usable fixes: no errors to plot";
    const auto [w, h] = labels.size(text, 14, true);
    labels.draw(text, 14, true, frame.left + (plot_w - w) / 2, frame.top + (plot_h - h) / 2, LabelBox::Kind::legend,
                palette::faint_text);
  }
  draw_legend(p, labels, fonts, W - kPad - kLegendW, frame.top, curves, x_max);
  detail::draw_plot_titles(labels, fonts, title, subtitle);

  labels.flush();
  RenderedMap out;
  out.image = p.finish();
  out.labels = std::move(labels.boxes);
  out.sidecar_json = cdf_sidecar(out.image, frame, x_max, markers, points.size(), options.log_cycles, errors.all.size(),
                                 std::move(sidecar_curves));
  out.png = encode_png(out.image);
  if (out.png.empty()) return failed(Failure::backend, "PNG encoding failed");
  return out;
}

}  // namespace sappo::render
