// The error's cumulative distribution: the share of fixes within each error of the truth, for
// all usable fixes, where the plan localizes, and the settled ones among those; a plot with
// axes, grid, the 1 cm and 2 cm marks the tool reports, and a legend on the right.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "plot.hpp"
#include "verify_views.hpp"
#include "views.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::render {
namespace {

using detail::kPlotPad;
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
  const double x_max_mm = x_max * 1000.0;
  const std::string axis_end = format_number(x_max_mm, x_max_mm == std::round(x_max_mm) ? 0 : 1) + " mm";  // "40 mm"

  const std::string title = options.title.empty() ? std::string("Error against the truth") : options.title;
  const std::string cycles = cycles_text(points.size(), options.log_cycles);
  std::string subtitle;
  if (errors.all.empty()) {
    subtitle = "No usable fixes in the " + cycles + ".";
  } else {
    subtitle = std::to_string(errors.all.size()) + (errors.all.size() == 1 ? " usable fix" : " usable fixes") + " in " +
               cycles + ": " + percent_text(share_within(errors.all, 0.010)) + " within 1 cm, " +
               percent_text(share_within(errors.all, 0.020)) + " within 2 cm; median " +
               mm_text(nearest_rank(errors.all, 50.0)) + ", p99 " + mm_text(nearest_rank(errors.all, 99.0)) + ".";
  }

  // Layout, in whole output pixels; CdfOptions' smallest size leaves a plot of 230 x 200.
  const int W = options.width, H = options.height;
  const detail::PlotFrame frame = detail::plot_frame(fonts, W, H, kLegendW, fonts.height(kNotePx, false) + 4, 0.0,
                                                     x_max_mm);  // the marks' names above it
  const int plot_top = frame.top, plot_left = frame.left, plot_right = frame.right, plot_bottom = frame.bottom;
  const int legend_x = W - kPad - kLegendW;
  const int plot_w = plot_right - plot_left, plot_h = plot_bottom - plot_top;
  auto px = [&](double error_mm, double percent) { return frame.at(error_mm, percent); };
  const double T = plot_top, B = plot_bottom;

  Painter p(*parts.target, W, H, kSupersample);
  if (!p.ok()) return failed(Failure::backend, p.error());
  Labeller labels(p, fonts, parts.scratch->labels);
  p.clear(palette::background);

  // Grid, the 1 cm and 2 cm marks, axes.
  int decimals = 0;
  const std::vector<double> x_ticks = ticks(0.0, x_max_mm, &decimals, 10.0);
  std::vector<double> markers;
  detail::draw_plot_axes(p, labels, fonts, frame, H, x_ticks, decimals, "error against the truth (mm)",
                         "share of fixes (%)", [&] {
                           for (const double m : kMarkersM) {
                             if (m > x_max) continue;
                             markers.push_back(m);
                             const double c = px(m * 1000.0, 0.0).x;
                             for (const auto& d : dashes(std::vector<Vec2>{{c, B}, {c, T}}, 6.0, 4.0))
                               p.stroke(d, 1.2, kMarker);
                           }
                         });
  // The marks' names above the plot, where no curve runs under them; centred on their lines
  // when there is room, else 1 cm's left of its line and 2 cm's right of its own.
  if (!markers.empty()) {
    const int h = fonts.height(kNotePx, false);
    const int w1 = labels.size("1 cm", kNotePx, false, 0).first, w2 = labels.size("2 cm", kNotePx, false, 0).first;
    const int c1 = static_cast<int>(std::lround(px(10.0, 0.0).x)), c2 = static_cast<int>(std::lround(px(20.0, 0.0).x));
    const bool apart = c2 - c1 >= (w1 + w2) / 2 + 6;
    labels.draw("1 cm", kNotePx, false, apart ? c1 - w1 / 2 : c1 - w1 - 2, plot_top - h - 2, LabelBox::Kind::legend,
                kMarker, 0);
    if (markers.size() > 1) {
      labels.draw("2 cm", kNotePx, false, apart ? c2 - w2 / 2 : c2 + 2, plot_top - h - 2, LabelBox::Kind::legend,
                  kMarker, 0);
    }
  }

  // The curves: the share within each error, one sample per pixel column.
  nlohmann::ordered_json sidecar_curves = nlohmann::ordered_json::array();
  std::vector<std::string> points_text;
  p.clip(plot_left - 2, plot_top - 2, plot_w + 4, plot_h + 4);
  for (const Curve& curve : curves) {
    const std::vector<double>& e = *curve.errors;
    nlohmann::ordered_json j;
    j["name"] = curve.name;
    j["label"] = curve.label;
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02X%02X%02X", curve.colour.r, curve.colour.g, curve.colour.b);
    j["colour"] = hex;
    j["fixes"] = e.size();
    nlohmann::ordered_json samples = nlohmann::ordered_json::array();
    if (!e.empty()) {
      j["median_mm"] = sidecar_mm(nearest_rank(e, 50.0));
      j["p99_mm"] = sidecar_mm(nearest_rank(e, 99.0));
      j["within_10mm_percent"] = std::round(share_within(e, 0.010) * 1e5) / 1e3;
      j["within_20mm_percent"] = std::round(share_within(e, 0.020) * 1e5) / 1e3;
      j["beyond_range_percent"] = std::round((1.0 - share_within(e, x_max)) * 1e5) / 1e3;
      std::vector<Vec2> line;
      line.reserve(static_cast<std::size_t>(plot_w) + 1);
      for (int k = 0; k <= plot_w; ++k) {
        const double x_m = x_max * k / plot_w;
        const double share = 100.0 * share_within(e, x_m);
        line.push_back(px(x_m * 1000.0, share));
        samples.push_back({std::round(x_m * 1e6) / 1e3, std::round(share * 1e3) / 1e3});
      }
      if (curve.dashed) {
        for (const auto& d : dashes(line, 7.0, 4.0)) p.stroke(d, kCurvePx, curve.colour);
      } else {
        p.stroke(line, kCurvePx, curve.colour);
      }
    }
    // A placeholder, replaced below by the points on one line.
    j["points"] = "@points:" + std::to_string(points_text.size()) + "@";
    points_text.push_back(samples.dump());
    sidecar_curves.push_back(std::move(j));
  }
  p.unclip();
  if (errors.all.empty()) {
    const std::string text = "No usable fixes: no errors to plot";
    const auto [w, h] = labels.size(text, 14, true);
    labels.draw(text, 14, true, plot_left + (plot_w - w) / 2, plot_top + (plot_h - h) / 2, LabelBox::Kind::legend,
                palette::faint_text);
  }

  // Legend on the right.
  {
    LegendRows rows(&p, &labels, fonts, legend_x, plot_top);
    rows.header("Share of fixes within an error");
    for (const Curve& curve : curves) {
      rows.row(curve.label, [&](double x0, double y0, double x1, double y1) {
        const double m = (y0 + y1) / 2;
        const std::vector<Vec2> swatch{{x0, m}, {x1, m}};
        if (curve.dashed) {
          for (const auto& d : dashes(swatch, 7.0, 4.0)) p.stroke(d, kCurvePx, curve.colour);
        } else {
          p.stroke(swatch, kCurvePx, curve.colour);
        }
      });
      const std::vector<double>& e = *curve.errors;
      std::vector<std::string> notes;
      if (e.empty()) {
        notes.push_back("no fixes");
      } else {
        notes.push_back(std::to_string(e.size()) + (e.size() == 1 ? " fix" : " fixes") + ": median " +
                        mm_text(nearest_rank(e, 50.0)) + ", p99 " + mm_text(nearest_rank(e, 99.0)));
        notes.push_back(percent_text(share_within(e, 0.010)) + " within 1 cm, " + percent_text(share_within(e, 0.020)) +
                        " within 2 cm");
        const double beyond = 1.0 - share_within(e, x_max);
        if (beyond > 0.0) notes.push_back(percent_text(beyond) + " beyond the axis (" + axis_end + ")");
      }
      rows.skip(-3);
      for (const auto& note : notes) {
        labels.draw(note, kNotePx, false, legend_x + LegendRows::kSwatchW + 8, rows.y(), LabelBox::Kind::legend,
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
  detail::draw_plot_titles(labels, fonts, title, subtitle);

  labels.flush();
  RenderedMap out;
  out.image = p.finish();
  out.labels = std::move(labels.boxes);
  nlohmann::ordered_json j = detail::plot_sidecar("error_cdf", out.image, frame);
  j["x_range_mm"] = {0.0, sidecar_mm(x_max)};
  nlohmann::ordered_json marks = nlohmann::ordered_json::array();
  for (const double m : markers) marks.push_back(sidecar_mm(m));
  j["markers_mm"] = std::move(marks);
  j["cycles"] = points.size();
  if (options.log_cycles > points.size()) j["log_cycles"] = options.log_cycles;
  j["fixes"] = errors.all.size();
  j["curves"] = std::move(sidecar_curves);
  // Indented as the maps' sidecars, but a curve's hundreds of points one per line would bury
  // the rest: each curve's points go on one line.
  std::string text = j.dump(2);
  for (std::size_t i = 0; i < points_text.size(); ++i) {
    const std::string placeholder = "\"@points:" + std::to_string(i) + "@\"";
    text.replace(text.find(placeholder), placeholder.size(), points_text[i]);
  }
  out.sidecar_json = text + "\n";
  out.png = encode_png(out.image);
  if (out.png.empty()) return failed(Failure::backend, "PNG encoding failed");
  return out;
}

}  // namespace sappo::render
