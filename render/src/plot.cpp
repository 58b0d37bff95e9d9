#include "plot.hpp"

#include <cmath>

namespace sappo::render::detail {

PlotFrame plot_frame(const Fonts& fonts, int width, int height, int legend_w, int above, double x_lo, double x_hi) {
  PlotFrame f;
  const int title_h = kPlotPad + fonts.height(kPlotTitlePx, true) + 2 + fonts.height(kPlotSubtitlePx, false) + 14;
  f.top = title_h + above;
  f.left = kPlotPad + fonts.height(kPlotAxisPx, false) + 6 + fonts.width("100", kPlotTickPx, false) + 10;
  f.right = width - kPlotPad - legend_w - 28;
  f.bottom = height - kPlotPad - fonts.height(kPlotAxisPx, false) - 6 - fonts.height(kPlotTickPx, false) - 8;
  f.x_lo = x_lo;
  f.x_hi = x_hi;
  return f;
}

void draw_plot_axes(Painter& p, Labeller& labels, const Fonts& fonts, const PlotFrame& f, int height,
                    const std::vector<double>& x_ticks, int decimals, const std::string& x_caption,
                    const std::string& y_caption, const std::function<void()>& marks) {
  const double L = f.left, T = f.top, R = f.right, B = f.bottom;
  for (int y = 0; y <= 100; y += 10) {
    const double r = f.at(f.x_lo, y).y;
    p.stroke(std::vector<Vec2>{{L, r}, {R, r}}, 1.0, kPlotGrid);
  }
  for (const double t : x_ticks) {
    const double c = f.at(t, 0.0).x;
    p.stroke(std::vector<Vec2>{{c, T}, {c, B}}, 1.0, kPlotGrid);
  }
  p.stroke(rect(L, T, R, B), 1.0, kPlotFrame, true);
  if (marks) marks();
  p.stroke(std::vector<Vec2>{{L, T}, {L, B}, {R, B}}, 1.2, palette::text);
  for (int y = 0; y <= 100; y += 10) {
    const Vec2 at = f.at(f.x_lo, y);
    p.stroke(std::vector<Vec2>{{L - 4, at.y}, {L, at.y}}, 1.0, palette::text);
    const std::string text = std::to_string(y);
    const auto [w, h] = labels.size(text, kPlotTickPx, false, 0);
    labels.draw(text, kPlotTickPx, false, f.left - 7 - w, static_cast<int>(std::lround(at.y)) - h / 2,
                LabelBox::Kind::legend, palette::text, 0);
  }
  for (const double t : x_ticks) {
    const Vec2 at = f.at(t, 0.0);
    p.stroke(std::vector<Vec2>{{at.x, B}, {at.x, B + 4}}, 1.0, palette::text);
    const std::string text = format_number(t, decimals);
    const int w = labels.size(text, kPlotTickPx, false, 0).first;
    labels.draw(text, kPlotTickPx, false, static_cast<int>(std::lround(at.x)) - w / 2, f.bottom + 6,
                LabelBox::Kind::legend, palette::text, 0);
  }
  const int plot_w = f.right - f.left, plot_h = f.bottom - f.top;
  const int xw = labels.size(x_caption, kPlotAxisPx, false, 0).first;
  labels.draw(x_caption, kPlotAxisPx, false, f.left + (plot_w - xw) / 2,
              height - kPlotPad - fonts.height(kPlotAxisPx, false), LabelBox::Kind::legend, palette::text, 0);
  const int yh = labels.size(y_caption, kPlotAxisPx, false, 0).first;  // its length, once turned upright
  labels.draw_up(y_caption, kPlotAxisPx, false, kPlotPad, f.top + (plot_h - yh) / 2, LabelBox::Kind::legend,
                 palette::text, 0);
}

void draw_plot_titles(Labeller& labels, const Fonts& fonts, const std::string& title, const std::string& subtitle) {
  labels.draw(title, kPlotTitlePx, true, kPlotPad, kPlotPad, LabelBox::Kind::title, palette::text, 0);
  labels.draw(subtitle, kPlotSubtitlePx, false, kPlotPad, kPlotPad + fonts.height(kPlotTitlePx, true) + 2,
              LabelBox::Kind::title, palette::faint_text, 0);
}

nlohmann::ordered_json plot_sidecar(const char* plot, const Image& image, const PlotFrame& f) {
  nlohmann::ordered_json j;
  j["format"] = "sappo-plot";
  j["version"] = 1;
  j["plot"] = plot;
  j["width"] = image.width;
  j["height"] = image.height;
  j["y_range_percent"] = {0.0, 100.0};
  j["plot_px"] = {{"left", f.left}, {"top", f.top}, {"right", f.right}, {"bottom", f.bottom}};
  return j;
}

}  // namespace sappo::render::detail
