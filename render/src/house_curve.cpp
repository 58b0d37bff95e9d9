// The house curve (SPEC §18): the localizable share of the planned rooms against the number of
// beacons, with the target's line and the plan marked: how much each further beacon buys.
#include <algorithm>
#include <cmath>

#include "sappo/geometry/text.hpp"
#include "plot.hpp"
#include "views.hpp"

namespace sappo::render {
namespace {

constexpr int kLegendW = 250;
constexpr int kSupersample = 3;
constexpr double kCurvePx = 2.0;
constexpr double kDotPx = 3.0;
constexpr Rgba kCurve{0x2C, 0x6E, 0xB5};
constexpr Rgba kTarget{0xC0, 0x39, 0x2B};
constexpr Rgba kPlan{0x1B, 0x1B, 0x1B};

std::vector<Vec2> disc(Vec2 c, double r) {
  std::vector<Vec2> out;
  for (int k = 0; k < 16; ++k)
    out.push_back(c + r * Vec2{std::cos(k * geometry::kPi / 8), std::sin(k * geometry::kPi / 8)});
  return out;
}

}  // namespace

bool HouseCurveOptions::IsValid(geometry::FieldError* error) const {
  if (width < 480 || width > 4000 || height < 320 || height > 4000) {
    if (error) *error = {"width, height", "must be 480..4000 by 320..4000 pixels"};
    return false;
  }
  if (!(target > 0.0 && target <= 1.0)) {
    if (error) *error = {"target", "must be in (0, 1]"};
    return false;
  }
  return true;
}

RenderedMap render_house_curve(MapRenderer& renderer, std::span<const HouseCurvePoint> curve,
                               const HouseCurveOptions& options) {
  using Failure = RenderedMap::Failure;
  if (geometry::FieldError why; !options.IsValid(&why)) return failed(Failure::options, why.str());
  if (curve.empty()) return failed(Failure::options, "the curve has no points");
  std::string error;
  Failure why = Failure::none;
  const RendererAccess::Parts parts = RendererAccess::ready(renderer, options.font_dir, &why, &error);
  if (why != Failure::none) return failed(why, error);
  const Fonts& fonts = *parts.fonts;

  const HouseCurvePoint& plan = curve.back();
  const double x_lo = 0.0, x_hi = static_cast<double>(plan.beacons) + 1.0;
  const std::string title = options.title.empty() ? std::string("Beacons against localizable floor") : options.title;
  const std::string subtitle = "The plan: " + std::to_string(plan.beacons) + " beacons, " +
                               geometry::percent(plan.localizable_fraction, 1) + " of the floor localizable (" +
                               geometry::fixed(plan.localizable_m2, 1) + " m²); target " +
                               geometry::percent(options.target, 0) + ".";

  const int W = options.width, H = options.height;
  const detail::PlotFrame frame = detail::plot_frame(fonts, W, H, kLegendW, 0, x_lo, x_hi);
  const int legend_x = W - detail::kPlotPad - kLegendW;
  auto px = [&](double beacons, double percent) { return frame.at(beacons, percent); };
  const double L = frame.left, R = frame.right;

  Painter p(*parts.target, W, H, kSupersample);
  if (!p.ok()) return failed(Failure::backend, p.error());
  Labeller labels(p, fonts, parts.scratch->labels);
  p.clear(palette::background);
  int decimals = 0;
  std::vector<double> x_ticks = ticks(x_lo, x_hi, &decimals, 12.0);
  x_ticks.erase(std::remove_if(x_ticks.begin(), x_ticks.end(), [](double t) { return t != std::round(t); }),
                x_ticks.end());
  detail::draw_plot_axes(p, labels, fonts, frame, H, x_ticks, 0, "beacons", "floor localizable (%)");

  const double target_y = px(0, options.target * 100.0).y;
  for (const auto& d : dashes(std::vector<Vec2>{{L, target_y}, {R, target_y}}, 7.0, 4.0)) p.stroke(d, 1.4, kTarget);
  std::vector<Vec2> line;
  for (const auto& point : curve)
    line.push_back(px(static_cast<double>(point.beacons), point.localizable_fraction * 100.0));
  p.stroke(line, kCurvePx, kCurve);
  for (const Vec2 q : line) p.fill({disc(q, kDotPx)}, kCurve);
  const Vec2 at = line.back();
  p.fill({disc(at, 2 * kDotPx)}, kPlan);

  LegendRows rows(&p, &labels, fonts, legend_x, frame.top);
  rows.header("Planned rooms");
  rows.row("n of the plan's beacons, best first", [&](double x0, double y0, double x1, double y1) {
    const double m = (y0 + y1) / 2;
    p.stroke(std::vector<Vec2>{{x0, m}, {x1, m}}, kCurvePx, kCurve);
    p.fill({disc({(x0 + x1) / 2, m}, kDotPx)}, kCurve);
  });
  rows.row("target (" + geometry::percent(options.target, 0) + ")", [&](double x0, double y0, double x1, double y1) {
    const double m = (y0 + y1) / 2;
    for (const auto& d : dashes(std::vector<Vec2>{{x0, m}, {x1, m}}, 7.0, 4.0)) p.stroke(d, 1.4, kTarget);
  });
  rows.row("the plan (" + std::to_string(plan.beacons) + " beacons)", [&](double x0, double y0, double x1, double y1) {
    p.fill({disc({(x0 + x1) / 2, (y0 + y1) / 2}, 2 * kDotPx)}, kPlan);
  });
  detail::draw_plot_titles(labels, fonts, title, subtitle);
  labels.flush();

  RenderedMap out;
  out.image = p.finish();
  out.labels = std::move(labels.boxes);
  nlohmann::ordered_json j = detail::plot_sidecar("house_curve", out.image, frame);
  j["x_range_beacons"] = {x_lo, x_hi};
  j["target"] = options.target;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& point : curve) {
    points.push_back({point.beacons, std::round(point.localizable_fraction * 1e6) / 1e6,
                      std::round(point.localizable_m2 * 1e6) / 1e6});
  }
  j["points"] = std::move(points);
  out.sidecar_json = j.dump(2) + "\n";
  out.png = encode_png(out.image);
  if (out.png.empty()) return failed(Failure::backend, "PNG encoding failed");
  return out;
}

}  // namespace sappo::render
