// SAPPO localization core: the robot's motion filter (not in the seed).
//
// A constant-velocity Kalman filter on the robot's position and velocity, updated with each
// cycle's ranges one by one (an extended Kalman filter: each range is linearized about the
// prediction). It averages over cycles in the frame where a driving robot moves in straight
// lines, where a range filter sees every range curve as the robot passes its beacon (a range's
// rate changes by v²/r per second even at constant speed), and it shares one velocity between
// all beacons: two ranges alone give a position whose error along the line of the beacons is
// HDOP times a range's, and the motion model is what holds it. The state lives in the object
// (no heap); the Localizer decides when it starts and which ranges it sees.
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

  // Takes over another filter's state and covariance, keeping its own noise.
  void follow(const MotionFilter& other) {
    for (int i = 0; i < 4; ++i) {
      x_[i] = other.x_[i];
      for (int j = 0; j < 4; ++j) p_[i][j] = other.p_[i][j];
    }
    t_ = other.t_;
    started_ = other.started_;
  }
  Vec2<T> position() const { return {x_[0], x_[1]}; }

  // (p − position)ᵀ (cov + P)⁻¹ (p − position): how many σ² a fix p with covariance cov lies
  // from the (predicted) state; infinity when the sum is singular.
  T distance2(Vec2<T> p, const Sym2<T>& cov) const {
    const Sym2<T> s{cov.xx + p_[0][0], cov.xy + p_[0][1], cov.yy + p_[1][1]};
    Sym2<T> inv;
    if (!s.invert(&inv)) return math::limits<T>::infinity();
    const T dx = p.x - x_[0], dy = p.y - x_[1];
    return dx * dx * inv.xx + T(2) * dx * dy * inv.xy + dy * dy * inv.yy;
  }

  // One range from a beacon (centre to centre, horizontal), of the given variance. A range
  // farther from the prediction than gate_sigmas of its innovation's σ is not taken (0: no
  // gate); one longer than predicted by more than late_clip_sigmas σ counts as only that much
  // longer (a late detection of a cycle or two passes any gate the noise needs; 0: no clip).
  // Returns false, changing nothing, for a range not taken or one at the beacon itself.
  bool update_range(Vec2<T> beacon, T range, T variance, T gate_sigmas, T late_clip_sigmas) {
    const T dx = x_[0] - beacon.x, dy = x_[1] - beacon.y;
    const T predicted = math::sqrt(dx * dx + dy * dy);
    if (!(predicted > T(1e-6))) return false;
    const T h0 = dx / predicted, h1 = dy / predicted;
    T ph[4];
    for (int i = 0; i < 4; ++i) ph[i] = p_[i][0] * h0 + p_[i][1] * h1;
    const T s = h0 * ph[0] + h1 * ph[1] + variance;
    if (!(s > T(0))) return false;
    T innovation = range - predicted;
    if (gate_sigmas > T(0) && innovation * innovation > gate_sigmas * gate_sigmas * s) return false;
    if (late_clip_sigmas > T(0)) {
      const T most = late_clip_sigmas * math::sqrt(s);
      if (innovation > most) innovation = most;
    }
    for (int i = 0; i < 4; ++i) x_[i] += ph[i] / s * innovation;
    // P − (PH)(PH)ᵀ/s, written to both halves from one: P stays exactly symmetric in float.
    for (int i = 0; i < 4; ++i) {
      for (int j = i; j < 4; ++j) p_[i][j] = p_[j][i] = p_[i][j] - ph[i] * ph[j] / s;
    }
    return true;
  }

 private:
  T x_[4] = {};      // x, y, vx, vy
  T p_[4][4] = {};   // covariance
  T t_ = T(0);
  T q_ = T(0.03);
  T speed_sigma_ = T(0.2);
  bool started_ = false;
};

}  // namespace sappo::core
