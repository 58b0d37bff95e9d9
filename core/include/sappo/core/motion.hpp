// SAPPO localization core: the robot's motion filter (not in the seed).
//
// A constant-velocity Kalman filter on the robot's position and velocity, updated with each
// cycle's ranges one by one (an extended Kalman filter: each range is linearized about the
// prediction). It averages over cycles in the frame where a driving robot moves in straight
// lines, where a range filter sees every range curve as the robot passes its beacon (a range's
// rate changes by v²/r per second even at constant speed), and it shares one velocity between
// all beacons: two ranges alone give a position whose error along the line of the beacons is
// HDOP times a range's, and the motion model is what holds it. The state lives in the object
// (no heap); the Localizer decides when it starts and which ranges it sees. MotionModels runs
// a smooth and an agile one as an interacting multiple model (turns, stops).
#pragma once

#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

template <class T>
class MotionFilter {
 public:
  // accel_psd: the white-noise acceleration's spectral density, m²/s³ (how briskly the robot
  // may change its velocity); speed_sigma_mps: the velocity's 1σ when the filter starts.
  void set_noise(T accel_psd, T speed_sigma_mps) {
    q_ = accel_psd;
    speed_sigma_ = speed_sigma_mps;
  }
  // Late detections: `share` of the ranges come late by whole carrier cycles of cycle_m,
  // 1 to `cycles` of them as likely, on top of the noise (0 share: every range is noise).
  void set_late(T share, T cycle_m, int cycles) {
    const bool on = share > T(0) && share < T(1) && cycle_m > T(0) && cycles > 0;
    late_odds_ = on ? share / (T(1) - share) / T(cycles) : T(0);
    late_cycle_m_ = cycle_m;
    late_cycles_ = on ? cycles : 0;
  }

  // The chance that a range off the prediction by `innovation` (of variance s) is noise,
  // not a late detection: the noise's density there against the late detections'.
  T chance_not_late(T innovation, T s) const {
    if (late_cycles_ == 0) return T(1);
    // φ((ν − kλ)/√s) / φ(ν/√s) = a^k·b^(k(k−1)/2), a = exp(λ(ν − λ/2)/s), b = exp(−λ²/s):
    // two exponentials for all k. Past 1e30 the chance is nil, in float too.
    const T lambda = late_cycle_m_;
    T e = lambda * (innovation - T(0.5) * lambda) / s;
    if (e > T(80)) e = T(80);
    const T a = math::exp(e), b = math::exp(-lambda * lambda / s);
    T term = a, step = a, late = a;
    for (int k = 2; k <= late_cycles_ && late < T(1e30); ++k) {
      step *= b;
      term *= step;
      late += term;
    }
    if (!(late < T(1e30))) return T(0);
    return T(1) / (T(1) + late_odds_ * late);
  }

  void reset() { started_ = false; }
  bool started() const { return started_; }

  // At position p with covariance cov (a fix's), standing still as far as it knows.
  void start(Vec2<T> p, const Sym2<T>& cov, T t_s) {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) p_[i][j] = T(0);
    }
    x_[0] = p.x;
    x_[1] = p.y;
    x_[2] = x_[3] = T(0);
    p_[0][0] = cov.xx;
    p_[0][1] = p_[1][0] = cov.xy;
    p_[1][1] = cov.yy;
    p_[2][2] = p_[3][3] = speed_sigma_ * speed_sigma_;
    t_ = t_s;
    started_ = true;
  }

  // Moves the state to t_s (no-op for t_s not later than the state's time).
  void predict(T t_s) {
    const T dt = t_s - t_;
    if (!(dt > T(0))) return;
    x_[0] += dt * x_[2];
    x_[1] += dt * x_[3];
    // P = F P Fᵀ with F = [I dt·I; 0 I], then + Q of white acceleration.
    for (int i = 0; i < 4; ++i) {  // rows: P ← F P
      p_[0][i] += dt * p_[2][i];
      p_[1][i] += dt * p_[3][i];
    }
    for (int i = 0; i < 4; ++i) {  // columns: P ← P Fᵀ
      p_[i][0] += dt * p_[i][2];
      p_[i][1] += dt * p_[i][3];
    }
    const T q3 = q_ * dt * dt * dt / T(3), q2 = q_ * dt * dt / T(2), q1 = q_ * dt;
    p_[0][0] += q3;
    p_[1][1] += q3;
    p_[0][2] += q2;
    p_[2][0] += q2;
    p_[1][3] += q2;
    p_[3][1] += q2;
    p_[2][2] += q1;
    p_[3][3] += q1;
    t_ = t_s;
  }

  Vec2<T> position() const { return {x_[0], x_[1]}; }

  // A range's innovation in units of its σ: (range − predicted) / √(HPHᵀ + variance).
  T normalized_innovation(Vec2<T> beacon, T range, T variance) const {
    T predicted, h[2], ph[4];
    if (!linearize(beacon, &predicted, h, ph)) return T(0);
    return (range - predicted) / math::sqrt(h[0] * ph[0] + h[1] * ph[1] + variance);
  }

  // Widens the position covariance along the beacon's direction just enough that the range
  // lies within `sigmas` of its innovation's σ: the state is contradicted by a range that
  // cannot be as short as it is unless the filter is off. False, changing nothing, when the
  // range already lay within them.
  bool widen_to(Vec2<T> beacon, T range, T variance, T sigmas) {
    T predicted, h[2], ph[4];
    if (!linearize(beacon, &predicted, h, ph) || !(sigmas > T(0))) return false;
    const T innovation = range - predicted;
    const T need = innovation * innovation / (sigmas * sigmas) - (h[0] * ph[0] + h[1] * ph[1] + variance);
    if (!(need > T(0))) return false;
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) p_[a][b] += need * h[a] * h[b];
    }
    return true;
  }

  // One range from a beacon (centre to centre, horizontal), of the given variance. A range
  // farther from the prediction than gate_sigmas of its innovation's σ is not taken (0: no
  // gate); one longer than predicted by more than late_clip_sigmas σ counts as only that much
  // longer (a late detection of a cycle or two passes any gate the noise needs; 0: no clip).
  // With set_late, a range then counts, in the state and in the covariance, by the chance
  // that it is not late: a reading 3σ long is more likely a late detection than noise.
  // Returns false, changing nothing, for a range not taken or one at the beacon itself.
  // log_likelihood, when given, gains the range's log-likelihood (less its constant) under
  // this filter's prediction: a range the gate leaves out counts as one at the gate.
  bool update_range(Vec2<T> beacon, T range, T variance, T gate_sigmas, T late_clip_sigmas,
                    T* log_likelihood = nullptr) {
    T predicted, h[2], ph[4];
    if (!linearize(beacon, &predicted, h, ph)) return false;
    const T s = h[0] * ph[0] + h[1] * ph[1] + variance;
    if (!(s > T(0))) return false;
    T innovation = range - predicted;
    if (gate_sigmas > T(0) && innovation * innovation > gate_sigmas * gate_sigmas * s) {
      if (log_likelihood) *log_likelihood -= T(0.5) * (gate_sigmas * gate_sigmas + math::log(s));
      return false;
    }
    // The likelihood: Gaussian, with a linear tail (Huber's) past the clip for late ranges.
    T penalty = innovation * innovation / s;
    // A range clipped from beyond 2σ (not noise, most likely: a late detection, or a filter
    // that is off along the range, too near the beacon, so that every range looks late)
    // shrinks the covariance as a range of the variance would that moved the state by as
    // much unclipped (the innovation's variance times innovation/2σ): else such a filter
    // would clip its way back while its covariance shrank as if it were on track. Within 2σ
    // it shrinks it as the Kalman update does.
    T shrink = s;
    // The chance that the range is noise, not late: it counts by as much.
    const T weight = chance_not_late(innovation, s);
    if (late_clip_sigmas > T(0)) {
      const T root = math::sqrt(s);
      const T most = late_clip_sigmas * root;
      if (innovation > most) {
        penalty = late_clip_sigmas * (T(2) * innovation / root - late_clip_sigmas);
        if (innovation > T(2) * root) shrink = s * innovation / (T(2) * root);
        innovation = most;
      }
    }
    if (log_likelihood) *log_likelihood -= T(0.5) * (penalty + math::log(s));
    if (!(weight > T(0))) return true;  // late beyond doubt: it tells the state nothing
    innovation *= weight;
    shrink /= weight;
    for (int i = 0; i < 4; ++i) x_[i] += ph[i] / s * innovation;
    // P − (PH)(PH)ᵀ/shrink, written to both halves from one: P stays exactly symmetric in float.
    for (int i = 0; i < 4; ++i) {
      for (int j = i; j < 4; ++j) p_[i][j] = p_[j][i] = p_[i][j] - ph[i] * ph[j] / shrink;
    }
    return true;
  }

 private:
  template <class>
  friend class MotionModels;

  // The predicted range to a beacon, its gradient h (the unit vector from the beacon) and
  // P·hᵀ; false at the beacon itself.
  bool linearize(Vec2<T> beacon, T* predicted, T h[2], T ph[4]) const {
    const T dx = x_[0] - beacon.x, dy = x_[1] - beacon.y;
    *predicted = math::sqrt(dx * dx + dy * dy);
    if (!(*predicted > T(1e-6))) return false;
    h[0] = dx / *predicted;
    h[1] = dy / *predicted;
    for (int i = 0; i < 4; ++i) ph[i] = p_[i][0] * h[0] + p_[i][1] * h[1];
    return true;
  }

  T x_[4] = {};      // x, y, vx, vy
  T p_[4][4] = {};   // covariance
  T t_ = T(0);
  T q_ = T(0.03);
  T late_odds_ = T(0);       // share / (1 − share) / cycles
  T late_cycle_m_ = T(0);
  int late_cycles_ = 0;
  T speed_sigma_ = T(0.2);
  bool started_ = false;
};

// Two motion filters, a smooth one and an agile one (more acceleration noise: turns, stops,
// bumps), as an interacting multiple model: before each cycle their states are mixed by the
// chance that the robot switched between driving smoothly and manoeuvring since the last
// (rates per second), each takes the cycle's ranges, and how well each predicted them
// (the product of the ranges' likelihoods) reweighs the two. The estimate is the weighted
// mixture. Without an agile filter it is the smooth filter alone.
template <class T>
class MotionModels {
 public:
  void set_noise(T smooth_psd, T agile_psd, T speed_sigma_mps, T to_agile_hz, T to_smooth_hz) {
    filter_[0].set_noise(smooth_psd, speed_sigma_mps);
    filter_[1].set_noise(agile_psd, speed_sigma_mps);
    two_ = agile_psd > T(0);
    to_agile_hz_ = to_agile_hz;
    to_smooth_hz_ = to_smooth_hz;
  }
  void reset() {
    filter_[0].reset();
    filter_[1].reset();
  }
  bool started() const { return filter_[0].started(); }
  // Late detections for both filters (see MotionFilter::set_late).
  void set_late(T share, T cycle_m, int cycles) {
    filter_[0].set_late(share, cycle_m, cycles);
    filter_[1].set_late(share, cycle_m, cycles);
  }

  // At a fix, standing still as far as they know, driving smoothly as likely as not.
  void start(Vec2<T> p, const Sym2<T>& cov, T t_s) {
    filter_[0].start(p, cov, t_s);
    filter_[1].start(p, cov, t_s);
    weight_[0] = two_ ? T(0.5) : T(1);
    weight_[1] = T(1) - weight_[0];
    combine();
  }

  // Mixes the two states for the switches that may have happened since their time, then
  // moves both to t_s (no-op for t_s not later than their time).
  void predict(T t_s) {
    const T dt = t_s - filter_[0].t_;
    if (!(dt > T(0))) return;
    if (two_) mix(dt);
    filter_[0].predict(t_s);
    if (two_) filter_[1].predict(t_s);
    log_likelihood_[0] = log_likelihood_[1] = T(0);
    combine();
  }

  // One range into both filters (see MotionFilter::update_range).
  void update_range(Vec2<T> beacon, T range, T variance, T gate_sigmas, T late_clip_sigmas) {
    filter_[0].update_range(beacon, range, variance, gate_sigmas, late_clip_sigmas, &log_likelihood_[0]);
    if (two_) filter_[1].update_range(beacon, range, variance, gate_sigmas, late_clip_sigmas, &log_likelihood_[1]);
  }

  // Both filters widened for one range (see MotionFilter::widen_to).
  void widen_to(Vec2<T> beacon, T range, T variance, T sigmas) {
    filter_[0].widen_to(beacon, range, variance, sigmas);
    if (two_) filter_[1].widen_to(beacon, range, variance, sigmas);
    combine();
  }

  // After a cycle's ranges: reweighs the filters by how well each predicted them.
  void finish() {
    if (two_) {
      const T top = log_likelihood_[0] > log_likelihood_[1] ? log_likelihood_[0] : log_likelihood_[1];
      T w0 = weight_[0] * math::exp(log_likelihood_[0] - top);
      T w1 = weight_[1] * math::exp(log_likelihood_[1] - top);
      const T sum = w0 + w1;
      if (sum > T(0)) {
        weight_[0] = w0 / sum;
        weight_[1] = w1 / sum;
      }
      // Neither drops to nothing: the other must be able to take over again.
      const T floor = T(1e-4);
      if (weight_[0] < floor) weight_[0] = floor, weight_[1] = T(1) - floor;
      if (weight_[1] < floor) weight_[1] = floor, weight_[0] = T(1) - floor;
    }
    log_likelihood_[0] = log_likelihood_[1] = T(0);
    combine();
  }

  Vec2<T> position() const { return {x_[0], x_[1]}; }
  const Sym2<T>& position_covariance() const { return pos_cov_; }
  const MotionFilter<T>& smooth() const { return filter_[0]; }
  const MotionFilter<T>& agile() const { return filter_[two_ ? 1 : 0]; }

  // (p − position)ᵀ (cov + P)⁻¹ (p − position) with the mixture's position covariance P:
  // how many σ² a fix p with covariance cov lies from the (predicted) estimate.
  T distance2(Vec2<T> p, const Sym2<T>& cov) const {
    const Sym2<T> s{cov.xx + pos_cov_.xx, cov.xy + pos_cov_.xy, cov.yy + pos_cov_.yy};
    Sym2<T> inv;
    if (!s.invert(&inv)) return math::limits<T>::infinity();
    const T dx = p.x - x_[0], dy = p.y - x_[1];
    return dx * dx * inv.xx + T(2) * dx * dy * inv.xy + dy * dy * inv.yy;
  }

 private:
  // The IMM's mixing step: filter j starts from the mixture of both, weighed by the chance
  // that the robot is in j's mode now having been in i's.
  void mix(T dt) {
    const T up = T(1) - math::exp(-to_agile_hz_ * dt);    // smooth → agile
    const T down = T(1) - math::exp(-to_smooth_hz_ * dt);  // agile → smooth
    const T pi[2][2] = {{T(1) - up, up}, {down, T(1) - down}};
    T prior[2];
    T x0[2][4];
    T p0[2][4][4];
    for (int j = 0; j < 2; ++j) {
      prior[j] = pi[0][j] * weight_[0] + pi[1][j] * weight_[1];
      const T w0 = prior[j] > T(0) ? pi[0][j] * weight_[0] / prior[j] : T(j == 0);
      const T w[2] = {w0, T(1) - w0};
      for (int a = 0; a < 4; ++a) x0[j][a] = w[0] * filter_[0].x_[a] + w[1] * filter_[1].x_[a];
      for (int a = 0; a < 4; ++a) {
        for (int b = a; b < 4; ++b) {
          T v = T(0);
          for (int i = 0; i < 2; ++i) {
            v += w[i] * (filter_[i].p_[a][b] + (filter_[i].x_[a] - x0[j][a]) * (filter_[i].x_[b] - x0[j][b]));
          }
          p0[j][a][b] = p0[j][b][a] = v;
        }
      }
    }
    for (int j = 0; j < 2; ++j) {
      for (int a = 0; a < 4; ++a) {
        filter_[j].x_[a] = x0[j][a];
        for (int b = 0; b < 4; ++b) filter_[j].p_[a][b] = p0[j][a][b];
      }
      weight_[j] = prior[j];
    }
  }

  // The estimate: the weighted mean of the filters' positions and its covariance.
  void combine() {
    const int n = two_ ? 2 : 1;
    x_[0] = x_[1] = T(0);
    for (int i = 0; i < n; ++i) {
      x_[0] += weight_[i] * filter_[i].x_[0];
      x_[1] += weight_[i] * filter_[i].x_[1];
    }
    pos_cov_ = {};
    for (int i = 0; i < n; ++i) {
      const T dx = filter_[i].x_[0] - x_[0], dy = filter_[i].x_[1] - x_[1];
      pos_cov_.xx += weight_[i] * (filter_[i].p_[0][0] + dx * dx);
      pos_cov_.xy += weight_[i] * (filter_[i].p_[0][1] + dx * dy);
      pos_cov_.yy += weight_[i] * (filter_[i].p_[1][1] + dy * dy);
    }
  }

  MotionFilter<T> filter_[2];
  T weight_[2] = {T(1), T(0)};
  T log_likelihood_[2] = {};
  T x_[2] = {};
  Sym2<T> pos_cov_;
  T to_agile_hz_ = T(0.5);
  T to_smooth_hz_ = T(2);
  bool two_ = false;
};

}  // namespace sappo::core
