#include "views.hpp"
#include "sappo/geometry/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sappo::render {

Labeller::Labeller(Painter& painter, const Fonts& fonts, std::vector<Rgba>& layer)
    : painter_(painter), fonts_(fonts), layer_(layer) {
  layer_.assign(static_cast<std::size_t>(painter.width()) * static_cast<std::size_t>(painter.height()),
                Rgba{0, 0, 0, 0});
}

void Labeller::composite(int x, int y, const TextBitmap& bitmap, Rgba colour) {
  const int w = painter_.width(), h = painter_.height();
  for (int r = 0; r < bitmap.height; ++r) {
    const int py = y + r;
    if (py < 0 || py >= h) continue;
    for (int c = 0; c < bitmap.width; ++c) {
      const int px = x + c;
      const std::uint32_t a = bitmap.alpha[static_cast<std::size_t>(r * bitmap.width + c)];
      if (px < 0 || px >= w || a == 0) continue;
      // "Over" in straight alpha, integers only so that every run gives the same bytes.
      Rgba& d = layer_[static_cast<std::size_t>(py) * static_cast<std::size_t>(w) + static_cast<std::size_t>(px)];
      const std::uint32_t da = d.a * (255 - a);  // scaled by 255
      const std::uint32_t out = a * 255 + da;    // scaled by 255
      auto mix = [&](std::uint8_t src, std::uint8_t dst) {
        return static_cast<std::uint8_t>((src * a * 255 + dst * da + out / 2) / out);
      };
      d = {mix(colour.r, d.r), mix(colour.g, d.g), mix(colour.b, d.b), static_cast<std::uint8_t>((out + 127) / 255)};
    }
  }
  dirty_ = true;
}

LabelBox Labeller::draw(std::string_view text, int px, bool bold, int x, int y, LabelBox::Kind kind, Rgba colour,
                        int halo) {
  const TextBitmap bitmap = fonts_.render(text, px, bold);
  if (halo > 0) composite(x, y, halo_of(bitmap, halo), palette::halo);
  composite(x + halo, y + halo, bitmap, colour);
  LabelBox box{kind, std::string(text), x, y, x + bitmap.width + 2 * halo, y + bitmap.height + 2 * halo, std::nullopt};
  boxes.push_back(box);
  return box;
}

LabelBox Labeller::draw_up(std::string_view text, int px, bool bold, int x, int y, LabelBox::Kind kind, Rgba colour,
                           int halo) {
  // Column c of the text becomes row (width − 1 − c) of the turned bitmap, row r its column r.
  auto turned = [](const TextBitmap& b) {
    TextBitmap t;
    t.width = b.height;
    t.height = b.width;
    t.alpha.assign(b.alpha.size(), 0);
    for (int r = 0; r < b.height; ++r) {
      for (int c = 0; c < b.width; ++c) {
        t.alpha[static_cast<std::size_t>((b.width - 1 - c) * t.width + r)] =
            b.alpha[static_cast<std::size_t>(r * b.width + c)];
      }
    }
    return t;
  };
  const TextBitmap bitmap = turned(fonts_.render(text, px, bold));
  if (halo > 0) composite(x, y, halo_of(bitmap, halo), palette::halo);
  composite(x + halo, y + halo, bitmap, colour);
  LabelBox box{kind, std::string(text), x, y, x + bitmap.width + 2 * halo, y + bitmap.height + 2 * halo, std::nullopt};
  boxes.push_back(box);
  return box;
}

std::pair<int, int> Labeller::size(std::string_view text, int px, bool bold, int halo) const {
  return {fonts_.render(text, px, bold).width + 2 * halo, fonts_.height(px, bold) + 2 * halo};
}

void Labeller::flush() {
  if (!dirty_) return;
  const Texture texture = painter_.upload(painter_.width(), painter_.height(), layer_);
  painter_.image(texture, {0.0, 0.0}, {static_cast<double>(painter_.width()), static_cast<double>(painter_.height())},
                 0.0, true);
  std::fill(layer_.begin(), layer_.end(), Rgba{0, 0, 0, 0});
  dirty_ = false;
}

RenderedMap failed(RenderedMap::Failure why, std::string error) {
  RenderedMap out;
  out.failure = why;
  out.error = std::move(error);
  return out;
}

nlohmann::ordered_json sidecar_head(View view, Layer layer, int width, int height) {
  nlohmann::ordered_json j;
  j["format"] = "sappo-map";
  j["version"] = 1;
  j["view"] = std::string(to_string(view));
  j["layer"] = std::string(to_string(layer));
  j["width"] = width;
  j["height"] = height;
  return j;
}

std::string layer_caption(Layer layer) {
  switch (layer) {
    case Layer::count:
      return "beacons that hear the robot";
    case Layer::hdop:
      return "HDOP where the robot is localizable";
    case Layer::error:
      return "expected position error (1\u03c3)";
  }
  return {};
}

Vec2 ring_centroid(const geometry::Ring& ring) {
  double a = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    const double w = geometry::cross(p, q);
    a += w;
    cx += (p.x + q.x) * w;
    cy += (p.y + q.y) * w;
  }
  if (std::fabs(a) < 1e-12) return ring.empty() ? Vec2{} : ring.front();
  return {cx / (3.0 * a), cy / (3.0 * a)};
}

std::vector<Vec2> arc_points(Vec2 centre, double radius, double start, double sweep, double max_step) {
  const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(sweep) / max_step)));
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i) {
    const double t = start + sweep * i / steps;
    out.push_back({centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)});
  }
  return out;
}

void draw_leader(Painter& painter, LabelBox& box, const std::pair<Vec2, Vec2>& tie, Rgba colour) {
  painter.stroke(std::vector<Vec2>{tie.first, tie.second}, 1.0, colour);
  painter.fill({arc_points(tie.first, 2.0, 0.0, 2 * geometry::kPi, 0.4)}, colour);
  box.leader = LabelBox::Leader{tie.first.x, tie.first.y, tie.second.x, tie.second.y};
}

std::vector<std::vector<Vec2>> dashes(std::span<const Vec2> points, double dash, double gap) {
  std::vector<std::vector<Vec2>> out;
  std::vector<Vec2> current;
  bool on = true;
  double left = dash;  // of the current dash or gap
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    Vec2 a = points[i];
    const Vec2 b = points[i + 1];
    double len = geometry::distance(a, b);
    while (len > 0.0) {
      const double step = std::min(left, len);
      const Vec2 m = a + (step / len) * (b - a);
      if (on) {
        if (current.empty()) current.push_back(a);
        current.push_back(m);
      }
      a = m;
      len -= step;
      left -= step;
      if (left <= 1e-12) {
        if (on && current.size() >= 2) out.push_back(std::move(current));
        current.clear();
        on = !on;
        left = on ? dash : gap;
      }
    }
  }
  if (on && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

std::string format_number(double v, int decimals) { return geometry::fixed(v, decimals); }

std::vector<double> ticks(double lo, double hi, int* decimals, double most) {
  const double steps[] = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
  double step = steps[0];
  for (double s : steps) {
    step = s;
    if ((hi - lo) / s <= most) break;
  }
  *decimals = step >= 1.0 ? 0 : 1;
  std::vector<double> out;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9; t += step) {
    out.push_back(t == 0.0 ? 0.0 : t);  // never "-0"
  }
  return out;
}

Rgba faded(Rgba c, double fade) {
  const auto f = static_cast<std::uint32_t>(std::lround(std::clamp(fade, 0.0, 1.0) * 256.0));
  auto mix = [f](std::uint8_t v) { return static_cast<std::uint8_t>((v * (256u - f) + 255u * f + 128u) >> 8); };
  return {mix(c.r), mix(c.g), mix(c.b), c.a};
}

int colour_bar(Painter* painter, Labeller* labeller, const Fonts& fonts, int x, int y, const ColourBar& bar) {
  constexpr int kText = 11;
  if (painter != nullptr && labeller != nullptr) {
    Painter* p = painter;
    std::vector<Rgba> texels(256);
    for (int i = 0; i < 256; ++i) texels[static_cast<std::size_t>(i)] = faded(bar.colour(i / 255.0), bar.fade);
    const Texture texture = p->upload(256, 1, texels);
    const double x0 = x, y0 = y, x1 = x + kColourBarW, y1 = y + kColourBarH;
    p->image(texture, {x0, y0}, {x1, y1});
    p->stroke(rect(x0, y0, x1, y1), 1.0, palette::faint_text, true);
    int decimals = 0;
    const std::vector<double> at = ticks(bar.lo, bar.hi, &decimals);
    for (std::size_t i = 0; i < at.size(); ++i) {
      const double t = at[i];
      const double tx = x0 + (t - bar.lo) / (bar.hi - bar.lo) * kColourBarW;
      const std::vector<Vec2> tick{{tx, y1}, {tx, y1 + 4}};
      p->stroke(tick, 1.0, palette::text);
      std::string label = format_number(t, decimals);
      const bool last = i + 1 == at.size() && std::fabs(t - bar.hi) < 1e-9;
      if (last && !bar.last_prefix.empty()) label = bar.last_prefix + label;
      const int w = labeller->size(label, kText, false, 0).first;
      // The last label, when it says "≥ 50", would stick out of the bar: it ends at its tick.
      const int lx = last && !bar.last_prefix.empty() ? static_cast<int>(std::lround(tx)) - w + 3
                                                      : static_cast<int>(std::lround(tx)) - w / 2;
      labeller->draw(label, kText, false, lx, static_cast<int>(y1) + 5, LabelBox::Kind::legend, palette::text, 0);
    }
  }
  // Room under the ticks for a line of the legend's text (12 px), whatever the labels' size.
  return kColourBarH + 5 + fonts.height(kText + 1, false);
}

LegendRows::LegendRows(Painter* painter, Labeller* labeller, const Fonts& fonts, int x, int y)
    : painter_(painter), labeller_(labeller), fonts_(fonts), x_(x), y_(y) {}

void LegendRows::header(const std::string& text) {
  if (drawing()) labeller_->draw(text, kText + 1, true, x_, y_, LabelBox::Kind::legend, palette::text, 0);
  y_ += kRow + 2;
}

void LegendRows::row(const std::string& caption, const std::function<void(double, double, double, double)>& paint) {
  if (drawing()) {
    const int sy = y_ + (fonts_.height(kText, false) - kSwatchH) / 2;
    paint(static_cast<double>(x_), static_cast<double>(sy), static_cast<double>(x_ + kSwatchW),
          static_cast<double>(sy + kSwatchH));
    labeller_->draw(caption, kText, false, x_ + kSwatchW + 8, y_, LabelBox::Kind::legend, palette::text, 0);
  }
  y_ += kRow;
}

int legend(Painter* painter, Labeller* labeller, const Fonts& fonts, const LegendSpec& spec, int x, int y) {
  Painter* p = painter;
  LegendRows rows(painter, labeller, fonts, x, y);
  if (spec.head) rows.skip(spec.head(painter, labeller, fonts, x, y));
  auto header = [&](const std::string& text) { rows.header(text); };
  auto row = [&](const std::string& caption, auto&& paint) { rows.row(caption, paint); };
  // The floor's colours, faded as the floor is.
  auto floor = [&](Rgba c) { return faded(c, spec.floor_fade); };
  auto flat = [&](Rgba colour, bool outline = true) {
    return [p, colour, outline](double x0, double y0, double x1, double y1) {
      p->fill({rect(x0, y0, x1, y1)}, colour);
      if (outline) p->stroke(rect(x0, y0, x1, y1), 1.0, palette::shaded(colour, 0.75), true);
    };
  };

  if (spec.layer == Layer::count) {
    header("Beacons that hear the robot");
    row("none", flat(floor(palette::count[0])));
    row("one: a range, not a fix", flat(floor(palette::count[1])));
    row("two: enough for a fix", flat(floor(palette::count[2])));
    row("three or more", flat(floor(palette::count[3])));
  } else {
    const bool error = spec.layer == Layer::error;
    header(error ? "Expected error, 1\u03c3 (mm)" : "HDOP (no unit)");
    const double scale = error ? spec.sigma_mm : 1.0;
    ColourBar bar;
    bar.lo = kHdopFloor * scale;
    bar.hi = spec.hdop_max * scale;
    bar.colour = [](double t) { return palette::viridis(t); };
    bar.fade = spec.floor_fade;
    rows.skip(colour_bar(p, labeller, fonts, x, rows.y(), bar) + 8);
    row("heard by fewer than 2 beacons", flat(floor(palette::few_beacons)));
    row("HDOP above " + format_number(spec.hdop_max, 1) + ": poor geometry", flat(floor(palette::poor_geometry)));
  }
  const Rgba hatch_base = floor(spec.layer == Layer::count ? palette::count[2] : palette::ambiguous_base);
  row("mirror ambiguity: no fix", [&](double x0, double y0, double x1, double y1) {
    p->fill({rect(x0, y0, x1, y1)}, hatch_base);
    // The floor's hatching: lines along x + y (world) are "/" on the page, kHatchPx apart.
    p->clip(static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0));
    for (double c = x0 - (y1 - y0); c < x1; c += kHatchPx) {
      p->stroke(std::vector<Vec2>{{c, y1}, {c + (y1 - y0), y0}}, kHatchWidthPx, floor(palette::hatch));
    }
    p->unclip();
    p->stroke(rect(x0, y0, x1, y1), 1.0, palette::shaded(hatch_base, 0.75), true);
  });
  row("beyond the robot's reach", flat(floor(palette::unreachable)));
  if (!spec.plan_items) return rows.y() - y;

  rows.skip(6);
  header("Plan");
  row("wall", [&](double x0, double y0, double x1, double y1) {
    const double m = (y0 + y1) / 2;
    p->stroke(std::vector<Vec2>{{x0, m}, {x1, m}}, 3.0, palette::wall);
  });
  row("open door", [&](double x0, double /*y0*/, double x1, double y1) {
    p->stroke(std::vector<Vec2>{{x0, y1}, {x0 + 5, y1}}, 3.0, palette::wall);
    p->stroke(std::vector<Vec2>{{x1 - 5, y1}, {x1, y1}}, 3.0, palette::wall);
    const double r = x1 - x0 - 10;
    p->stroke(std::vector<Vec2>{{x0 + 5, y1}, {x0 + 5, y1 - r}}, 1.0, palette::door_mark);
    p->stroke(arc_points({x0 + 5, y1}, r, -geometry::kPi / 2, geometry::kPi / 2), 1.0, palette::door_mark);
  });
  row("closed door", [&](double x0, double y0, double x1, double y1) {
    const double m = (y0 + y1) / 2;
    p->stroke(std::vector<Vec2>{{x0, m}, {x0 + 5, m}}, 3.0, palette::wall);
    p->stroke(std::vector<Vec2>{{x0 + 5, m}, {x1 - 5, m}}, 4.0, palette::closed_door);
    p->stroke(std::vector<Vec2>{{x1 - 5, m}, {x1, m}}, 3.0, palette::wall);
  });
  row("obstacle, darker is taller (0 to " + format_number(spec.ceiling_m, 1) + " m)", [&](double x0, double y0,
                                                                                          double x1, double y1) {
    const int n = 4;
    for (int i = 0; i < n; ++i) {
      const double a = x0 + (x1 - x0) * i / n, b = x0 + (x1 - x0) * (i + 1) / n;
      p->fill({rect(a, y0, b, y1)}, palette::obstacle(spec.ceiling_m * (i + 0.5) / n, spec.ceiling_m));
    }
    p->stroke(rect(x0, y0, x1, y1), 1.0, palette::shaded(palette::obstacle(spec.ceiling_m, spec.ceiling_m), 0.8), true);
  });
  const std::string arc = spec.arc_deg > 0.0 ? format_number(spec.arc_deg, 0) + "\u00b0 arc" : "arc";
  row("beacon and its " + arc, [&](double x0, double /*y0*/, double x1, double y1) {
    std::vector<Vec2> symbol;
    if (spec.arc_deg >= 360.0) {
      symbol = arc_points({(x0 + x1) / 2, y1 - 6}, 7.0, 0.0, 2 * geometry::kPi, 0.2);
    } else {
      // The map's wedge, opening downwards; 90° when the beacons' arcs differ.
      const Vec2 c{(x0 + x1) / 2, y1 - 13};
      const double half = geometry::deg_to_rad(spec.arc_deg > 0.0 ? spec.arc_deg : 90.0) / 2;
      symbol.push_back(c);
      for (const Vec2 q : arc_points(c, 13.0, geometry::kPi / 2 - half, 2 * half)) symbol.push_back(q);
    }
    p->fill({symbol}, palette::beacon);
    p->stroke(symbol, 1.2, palette::beacon_edge, true);
  });
  const std::string reach = spec.blind_radius_m > 0.0 ? " (" + format_number(spec.blind_radius_m, 2) + " m)" : "";
  if (spec.blind_zones) {
    row("blind zone under a beacon" + reach, [&](double x0, double /*y0*/, double x1, double y1) {
      const Vec2 c{(x0 + x1) / 2, y1 + 4};
      const auto outline = arc_points(c, 15.0, -geometry::kPi * 0.8, geometry::kPi * 0.6);
      for (const auto& d : dashes(outline, 4.0, 3.0)) p->stroke(d, 1.3, palette::beacon);
    });
  }
  if (spec.routes) {
    row("circulation route", [&](double x0, double y0, double x1, double y1) {
      const std::vector<Vec2> line{{x0 + 2, y1 - 2}, {(x0 + x1) / 2, y0 + 3}, {x1 - 2, y1 - 4}};
      p->stroke(line, 2.0, palette::route);
    });
  }
  return rows.y() - y;
}

}  // namespace sappo::render
