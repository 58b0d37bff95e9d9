// SAPPO localization core: the beam link model (SPEC §14), the alternative to the sector of §3.
//
// A 40 kHz transducer is a piston in a baffle: its gain falls off axis as 2·J1(x)/x with
// x = k·a·sin θ, down to a floor (side lobes, housing, reflections from the can). A link is
// heard when spreading, air absorption and both ends' off-axis losses leave a non-negative
// margin against R0, the on-axis range. The robot and the tool evaluate the same formulas:
// the tool in double, the robot in float.
#pragma once

#include "sappo/core/scalar.hpp"

namespace sappo::core::beam {

// 2·J1(x)/x for 0 ≤ x ≤ 3.8317 (the first zero of J1), by its power series
// Σ (−1)^m (x/2)^{2m} / (m! (m+1)!): 14 terms keep it within 1e-12 there, no division at 0.
template <class T>
T piston_directivity(T x) {
  const T q = (x / T(2)) * (x / T(2));
  T term = T(1), sum = T(1);
  for (int m = 1; m < 14; ++m) {
    term *= -q / (T(m) * T(m + 1));
    sum += term;
  }
  return sum;
}

// The first zero of J1: beyond it the main lobe has ended.
inline constexpr double kFirstNull = 3.8317059702075123;

// Gain in dB of a piston of radius `a` at wavenumber `k` (2π f / c), `sin_theta` off axis;
// never below `floor_db`. G(0) = 0.
template <class T>
T gain_db(T sin_theta, T k_a, T floor_db) {
  const T x = k_a * (sin_theta < T(0) ? -sin_theta : sin_theta);
  if (x >= T(kFirstNull)) return floor_db;
  T d = piston_directivity(x);
  if (d < T(0)) d = -d;
  if (!(d > T(0))) return floor_db;
  const T g = T(20) * math::log(d) / T(2.302585092994046);
  return g > floor_db ? g : floor_db;
}

// Air absorption at `frequency_hz`, in dB per metre, by ISO 9613-1 (pure-tone, at sea-level
// pressure) from the temperature and relative humidity. 40 kHz at 20 °C, 50 %: about 1.32.
template <class T>
T air_absorption_db_per_m(T frequency_hz, T temperature_c, T humidity_pct) {
  const T t = temperature_c + T(273.15);
  const T t0 = T(293.15), t01 = T(273.16);
  // Molar concentration of water vapour (%): the saturation pressure ratio 10^C.
  const T c = T(-6.8346) * math::exp(T(1.261) * math::log(t01 / t)) + T(4.6151);
  const T h = humidity_pct * math::exp(c * T(2.302585092994046));
  const T tr = t / t0;
  const T fr_o = T(24) + T(4.04e4) * h * (T(0.02) + h) / (T(0.391) + h);
  const T fr_n = (T(9) + T(280) * h * math::exp(T(-4.170) * (math::exp(-math::log(tr) / T(3)) - T(1)))) / math::sqrt(tr);
  const T f2 = frequency_hz * frequency_hz;
  const T classical = T(1.84e-11) * math::sqrt(tr);
  const T inv_tr52 = T(1) / (tr * tr * math::sqrt(tr));
  const T oxygen = T(0.01275) * math::exp(T(-2239.1) / t) / (fr_o + f2 / fr_o);
  const T nitrogen = T(0.1068) * math::exp(T(-3352.0) / t) / (fr_n + f2 / fr_n);
  return T(8.686) * f2 * (classical + inv_tr52 * (oxygen + nitrogen));
}

// What a link needs besides its geometry.
template <class T>
struct Link {
  T k_a = T(0);              // wavenumber × piston radius
  T floor_db = T(-20);       // gain floor
  T absorption_db_m = T(0);  // α_air
  T r0_m = T(0);             // on-axis range
};

// What spreading and absorption leave of an on-axis link of slant length `s`, in dB:
// 20·log10(R0/s) + α·(R0 − s).
template <class T>
T path_margin_db(const Link<T>& link, T s) {
  if (!(s > T(0))) s = T(1e-6);
  return T(20) * math::log(link.r0_m / s) / T(2.302585092994046) + link.absorption_db_m * (link.r0_m - s);
}

// The margin in dB of a link of slant length `s`, the emitter `sin_t` off axis and the best
// receiver `sin_r` off axis: 20·log10(R0/s) + α·(R0 − s) + G(θ_t) + G(θ_r). Heard iff ≥ 0.
template <class T>
T margin_db(const Link<T>& link, T s, T sin_t, T sin_r) {
  return path_margin_db(link, s) + gain_db(sin_t, link.k_a, link.floor_db) + gain_db(sin_r, link.k_a, link.floor_db);
}

// The gain by the cosine of the off-axis angle, as the geometry gives it. The piston radiates
// into its front half-space: at or beyond 90° off axis (cos θ ≤ 0) only the floor is left,
// never the mirror of the main lobe that sin θ alone would give behind the can.
template <class T>
T gain_db_cos(T cos_theta, T k_a, T floor_db) {
  if (!(cos_theta > T(0))) return floor_db;
  const T c2 = cos_theta * cos_theta;
  return gain_db(c2 >= T(1) ? T(0) : math::sqrt(T(1) - c2), k_a, floor_db);
}

// margin_db by the cosines of both ends' off-axis angles.
template <class T>
T margin_db_cos(const Link<T>& link, T s, T cos_t, T cos_r) {
  return path_margin_db(link, s) + gain_db_cos(cos_t, link.k_a, link.floor_db) +
         gain_db_cos(cos_r, link.k_a, link.floor_db);
}

// R0 such that a link losing `loss_db` off axis (−2·G(κ/2): both ends at the sector's cone edge) reaches
// exactly `range_m`: 20·log10(R0/R) + α·(R0 − R) = loss_db. The left side grows with R0, so
// bisection finds it.
template <class T>
T calibrated_r0(T range_m, T absorption_db_m, T loss_db) {
  auto f = [&](T r0) { return T(20) * math::log(r0 / range_m) / T(2.302585092994046) + absorption_db_m * (r0 - range_m) - loss_db; };
  T lo = range_m, hi = range_m;
  if (f(lo) > T(0)) {
    while (f(lo) > T(0) && lo > T(1e-6)) lo *= T(0.5);
  } else {
    while (f(hi) < T(0) && hi < T(1e9)) hi *= T(2);
  }
  for (int i = 0; i < 200 && hi - lo > T(1e-12) * hi; ++i) {
    const T mid = (lo + hi) / T(2);
    (f(mid) < T(0) ? lo : hi) = mid;
  }
  return (lo + hi) / T(2);
}

// SPEC §14's link of one beacon from the plan's numbers: k·a from the carrier and `speed_mps`
// (the speed of sound at the plan's temperature), the floor, α_air, and R0: `r0_m` when > 0,
// else calibrated so that a link with both ends cone/2 off axis reaches exactly `range_m`.
// The tool's coverage and the robot header's tables both take their links from here.
template <class T>
Link<T> plan_link(T speed_mps, T frequency_hz, T piston_radius_m, T floor_db, T absorption_db_m, T r0_m, T range_m,
                  T cone_rad) {
  Link<T> link;
  link.k_a = T(2) * T(3.14159265358979323846) * frequency_hz / speed_mps * piston_radius_m;
  link.floor_db = floor_db;
  link.absorption_db_m = absorption_db_m;
  const T edge = gain_db(math::sin(cone_rad / T(2)), link.k_a, floor_db);
  link.r0_m = r0_m > T(0) ? r0_m : calibrated_r0(range_m, absorption_db_m, T(-2) * edge);
  return link;
}

}  // namespace sappo::core::beam
