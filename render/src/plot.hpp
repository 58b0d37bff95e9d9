// What the plots (verify's error CDF, the plan's house curve) share (internal header): a
// percent axis up the left and ticks along the bottom with their grid, the frame, the
// captions, the title, and the head of the sidecar that says where the plot lies.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "views.hpp"

namespace sappo::render::detail {

inline constexpr int kPlotPad = 16;
inline constexpr int kPlotTitlePx = 18, kPlotSubtitlePx = 12, kPlotAxisPx = 12, kPlotTickPx = 11;
inline constexpr Rgba kPlotGrid{0xE4, 0xE4, 0xE4};
inline constexpr Rgba kPlotFrame{0xBD, 0xBD, 0xBD};

struct PlotFrame {
  int left = 0, top = 0, right = 0, bottom = 0;  // the plot, in output pixels
  double x_lo = 0.0, x_hi = 1.0;                 // what the x axis spans
  Vec2 at(double x, double percent) const {
    return {left + (x - x_lo) / (x_hi - x_lo) * (right - left), bottom - percent / 100.0 * (bottom - top)};
  }
};

// The plot in a width × height picture: below the title (and `above` pixels more), left of a
// legend `legend_w` wide, above the x axis's ticks and caption.
PlotFrame plot_frame(const Fonts& fonts, int width, int height, int legend_w, int above, double x_lo, double x_hi);

// The grid every 10 % and at every x tick, the frame, then `marks` (drawn over them, under the
// axes), the axes with their ticks and labels, and the two captions.
void draw_plot_axes(Painter& p, Labeller& labels, const Fonts& fonts, const PlotFrame& f, int height,
                    const std::vector<double>& x_ticks, int decimals, const std::string& x_caption,
                    const std::string& y_caption, const std::function<void()>& marks = {});

void draw_plot_titles(Labeller& labels, const Fonts& fonts, const std::string& title, const std::string& subtitle);

// The sidecar's first keys: the format, the plot's name, the picture's size, the y range and the
// plot's pixel box (x's range, in the plot's own unit, is the caller's).
nlohmann::ordered_json plot_sidecar(const char* plot, const Image& image, const PlotFrame& f);

}  // namespace sappo::render::detail
