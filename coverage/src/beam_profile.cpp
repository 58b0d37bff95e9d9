// Polar profiles: the heard set of a margin M(d, bearing) as intervals of distance per bearing,
// and the region they bound.
//
// Why polar: the margin of SPEC §14 depends only on the distance and the bearing from the
// beacon, and is not monotone in distance everywhere (spreading falls with distance while both
// ends' off-axis gains rise as the elevation flattens), so a ray from the beacon can enter and
// leave the heard set more than once. Per bearing the sign changes are bracketed by sampling
// and bisected; between bearings the boundary is a chord.
#include "beam_profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

namespace sappo::coverage {
namespace {

using geometry::FixedPath;
using geometry::kPi;
using Interval = PolarProfile::Interval;

// A wedge is halved while its middle bearing's ends lie farther than this from the chords
// between its ends' (a kink where a gain leaves its floor, a jump where an interval ends). A
// circle of 10 m stays within 0.1 mm of 0.5° chords and is never split.
constexpr double kChord_m = 2e-4;
constexpr double kBisect_m = 1e-9;

// The extremum of m over [a, b] by golden-section search (a minimum when `lowest`): where the
// samples show a local minimum still heard (or maximum still deaf), the margin may cross 0
// and back between two samples. It does so at a kink (a gain leaving its floor), a dip of a
// centimetre or less, narrower than the samples' spacing.
double extremum(const std::function<double(double)>& m, double a, double b, bool lowest) {
  constexpr double kGolden = 0.6180339887498949;
  double x1 = b - kGolden * (b - a), x2 = a + kGolden * (b - a);
  double f1 = m(x1), f2 = m(x2);
  for (int i = 0; i < 60 && b - a > kBisect_m; ++i) {
    if (lowest ? f1 < f2 : f1 > f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - kGolden * (b - a), f1 = m(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + kGolden * (b - a), f2 = m(x2);
    }
  }
  return (lowest ? f1 < f2 : f1 > f2) ? x1 : x2;
}

std::vector<Interval> heard_along(const MarginFn& margin, double d_cap, double bearing) {
  std::vector<Interval> out;
  if (!(d_cap > 0.0)) return out;
  const std::function<double(double)> m = [&](double d) { return margin(d, bearing); };
  std::vector<double> ds(kProfileSamples + 1), ms(kProfileSamples + 1);
  for (int k = 0; k <= kProfileSamples; ++k) {
    ds[k] = d_cap * k / kProfileSamples;
    ms[k] = m(ds[k]);
  }
  // Local extrema on the heard (deaf) side get their true extremum added as a sample.
  std::vector<double> d_all, m_all;
  for (int k = 0; k <= kProfileSamples; ++k) {
    if (k > 0 && k < kProfileSamples) {
      const bool dip = ms[k] >= 0.0 && ms[k] <= ms[k - 1] && ms[k] <= ms[k + 1];
      const bool bump = ms[k] < 0.0 && ms[k] >= ms[k - 1] && ms[k] >= ms[k + 1];
      if (dip || bump) {
        const double x = extremum(m, ds[k - 1], ds[k + 1], dip);
        const double fx = m(x);
        if ((fx >= 0.0) != (ms[k] >= 0.0) && x != ds[k]) {
          if (x < ds[k]) d_all.push_back(x), m_all.push_back(fx);
          d_all.push_back(ds[k]), m_all.push_back(ms[k]);
          if (x > ds[k]) d_all.push_back(x), m_all.push_back(fx);
          continue;
        }
      }
    }
    d_all.push_back(ds[k]);
    m_all.push_back(ms[k]);
  }
  bool in = m_all[0] >= 0.0;
  double start = 0.0;
  for (std::size_t k = 1; k < d_all.size(); ++k) {
    const bool now = m_all[k] >= 0.0;
    if (now == in) continue;
    // heard(a) == in, heard(b) == now: the boundary lies between.
    double a = d_all[k - 1], b = d_all[k];
    while (b - a > kBisect_m) {
      const double mid = 0.5 * (a + b);
      ((m(mid) >= 0.0) == in ? a : b) = mid;
    }
    if (in)
      out.push_back({start, a});  // the last heard distance
    else
      start = b;  // the first heard one
    in = now;
  }
  if (in) out.push_back({start, d_cap});
  return out;
}

// Whether the wedge from a to b needs its middle bearing `mid`: the number of intervals changes,
// or an end at the middle lies farther than kChord_m from the chord between its ends.
bool needs_middle(const std::vector<Interval>& a, const std::vector<Interval>& mid, const std::vector<Interval>& b,
                  double half_angle) {
  if (a.size() != b.size() || a.size() != mid.size()) return true;
  auto off_chord = [&](double r1, double r, double r2) {
    const double chord = r1 + r2 > 0.0 ? 2.0 * r1 * r2 * std::cos(half_angle) / (r1 + r2) : 0.0;
    return std::abs(r - chord) > kChord_m;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (off_chord(a[i].lo, mid[i].lo, b[i].lo) || off_chord(a[i].hi, mid[i].hi, b[i].hi)) return true;
  }
  return false;
}

}  // namespace

PolarProfile polar_profile(const MarginFn& margin, double d_cap, double base_step_rad) {
  PolarProfile p;
  const int n = std::max(4, static_cast<int>(std::ceil(2.0 * kPi / base_step_rad - 1e-9)));
  const double step = 2.0 * kPi / n;
  p.base_step_rad = step;
  // Bearings −π + j·step: 0 and ±π are on the grid, and so are ±arc/2 whenever arc/2 is a
  // multiple of the step (±45° and ±90° at 0.5°), where the sector's arc ends.
  struct Sample {
    double bearing;
    std::vector<Interval> heard;
  };
  auto sample = [&](double bearing) { return Sample{bearing, heard_along(margin, d_cap, bearing)}; };
  std::vector<Sample> out;
  // Halves a wedge until its middle lies on its chords or it is kProfileMinStep_rad wide: where
  // an interval appears or vanishes the error is confined to a wedge that narrow. A middle
  // that is not needed is not kept: the equal-area radii are those of the base step.
  auto refine = [&](auto&& self, const Sample& a, const Sample& b) -> void {
    if (b.bearing - a.bearing <= kProfileMinStep_rad) return;
    Sample mid = sample(0.5 * (a.bearing + b.bearing));
    if (!needs_middle(a.heard, mid.heard, b.heard, 0.5 * (b.bearing - a.bearing))) return;
    self(self, a, mid);
    out.push_back(mid);
    self(self, mid, b);
  };
  Sample first = sample(-kPi);
  out.push_back(first);
  Sample prev = first;
  for (int j = 1; j <= n; ++j) {
    // The last bearing is the first one again, a full turn on.
    Sample next = j == n ? Sample{kPi, first.heard} : sample(-kPi + j * step);
    refine(refine, prev, next);
    out.push_back(next);
    prev = std::move(next);
  }
  for (auto& s : out) {
    p.bearings.push_back(s.bearing);
    p.heard.push_back(std::move(s.heard));
  }
  return p;
}

Region profile_region(const PolarProfile& profile, Vec2 centre, double yaw_rad) {
  const std::size_t n = profile.bearings.size();
  if (n < 2) return {};
  std::size_t bands = 0;
  for (const auto& h : profile.heard) bands = std::max(bands, h.size());
  if (bands == 0) return {};
  const double h = profile.base_step_rad;
  const double scale = std::sqrt(h / std::sin(h));
  // Bearings with fewer intervals get empty ones [end, end] at their outer end, so that every
  // bearing has `bands` and band k is the ring between radii lo_k and hi_k: the outer star
  // polygon counter-clockwise, the inner one clockwise; non-zero filling leaves exactly the
  // bands (the radii are sorted along every ray, so the star polygons nest).
  std::vector<FixedPath> paths;
  auto star = [&](std::size_t k, bool outer) {
    FixedPath path;
    bool any = false;
    for (std::size_t i = 0; i + 1 < n; ++i) {  // the last bearing repeats the first
      const std::size_t j = outer ? i : n - 2 - i;
      const auto& iv = profile.heard[j];
      const double end = iv.empty() ? 0.0 : iv.back().hi;
      const double r = k < iv.size() ? (outer ? iv[k].hi : iv[k].lo) : end;
      any = any || r > 0.0;
      const double t = yaw_rad + profile.bearings[j];
      const auto q = geometry::to_fixed(centre + (r * scale) * Vec2{std::cos(t), std::sin(t)});
      if (path.empty() || !(path.back() == q)) path.push_back(q);
    }
    while (path.size() > 1 && path.front() == path.back()) path.pop_back();
    if (any && path.size() >= 3) paths.push_back(std::move(path));
  };
  for (std::size_t k = 0; k < bands; ++k) {
    star(k, true);
    star(k, false);
  }
  return Region::union_of_paths(std::move(paths));
}

namespace detail {

std::shared_ptr<const PolarProfile> shared_beam_profile(const HearingGeometry& g) {
  const BeamLink& l = g.beam;
  const double dz = g.beacon_z - g.emitter_z;
  const std::array<double, 9> key{l.k_a,
                                  l.floor_db,
                                  l.absorption_db_m,
                                  l.r0_m,
                                  l.cos_emitter,
                                  l.cos_tilt,
                                  l.sin_tilt,
                                  static_cast<double>(l.receivers),
                                  dz};
  static std::mutex mutex;
  static std::map<std::array<double, 9>, std::shared_ptr<const PolarProfile>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    // Gains never exceed 0 dB, so beyond the slant R0 the margin is negative.
    const double d_cap = l.r0_m > std::abs(dz) ? std::sqrt(l.r0_m * l.r0_m - dz * dz) : 0.0;
    HearingGeometry local = g;
    local.profile.reset();
    slot = std::make_shared<const PolarProfile>(polar_profile(
        [local](double d, double bearing) { return beam_margin_db(local, d, bearing); }, d_cap, kBeamProfileStep_rad));
  }
  return slot;
}

void profile_extent(const PolarProfile& profile, double arc_rad, double& d_min, double& d_max) {
  d_max = 0.0;
  d_min = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < profile.bearings.size(); ++j) {
    const auto& iv = profile.heard[j];
    if (iv.empty()) continue;
    d_max = std::max(d_max, iv.back().hi);
    if (arc_rad >= 2.0 * kPi || std::abs(profile.bearings[j]) <= arc_rad / 2.0 + 1e-12) {
      d_min = std::min(d_min, iv.front().lo);
    }
  }
  if (!std::isfinite(d_min)) d_min = d_max;
}

}  // namespace detail
}  // namespace sappo::coverage
