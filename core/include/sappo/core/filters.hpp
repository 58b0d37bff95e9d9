// SAPPO localization core: the per-beacon range filters of seed §13.
//
// Each filters one beacon's distances; all start from the first value they see, keep their
// state in the object (no heap) and return the filtered value from update(). RangeSmoother
// holds one beacon's set and applies the one the options pick.
#pragma once

#include "sappo/core/scalar.hpp"

namespace sappo::core {

// The optional range filter per beacon (seed §13; kMedian and kTrack are ours). kTrack takes
// the range from the range gate's alpha-beta tracker (track_alpha, track_beta), which follows
// the range's rate: no lag behind a robot moving at constant speed. kMotion filters no range
// but the position (motion.hpp; the motion_* options).
enum class RangeFilter : uint8_t { kNone, kMovingAverage, kEma, kKalman, kMedian, kTrack, kMotion };

// The last `window` values (fewer until that many arrived), in a ring of kMaxWindow slots;
// the window is chosen at run time, 1..kMaxWindow. The storage of the moving filters below.
template <class T, int kMaxWindow>
class RingWindow {
  static_assert(kMaxWindow >= 1, "a window needs room for one value");

 public:
  // Clamped to 1..kMaxWindow; clears the history.
  void set_window(int window) {
    window_ = window < 1 ? 1 : (window > kMaxWindow ? kMaxWindow : window);
    clear();
  }
  int window() const { return window_; }
  int count() const { return count_; }

 protected:
  void clear() {
    count_ = 0;
    next_ = 0;
  }
  // Stores x; when the window was full, the value it replaces goes to *evicted (true).
  bool push(T x, T* evicted) {
    const bool full = count_ == window_;
    if (full) {
      *evicted = values_[next_];
    } else {
      ++count_;
    }
    values_[next_] = x;
    next_ = next_ + 1 == window_ ? 0 : next_ + 1;
    return full;
  }
  bool wrapped() const { return next_ == 0; }  // the ring just came round

  T values_[kMaxWindow] = {};
  int window_ = kMaxWindow;
  int count_ = 0;
  int next_ = 0;
};

// Seed eq. 26: the mean of the last `window` values (fewer until that many arrived).
template <class T, int kMaxWindow>
class MovingAverage : public RingWindow<T, kMaxWindow> {
  using Ring = RingWindow<T, kMaxWindow>;

 public:
  explicit MovingAverage(int window = kMaxWindow) { set_window(window); }

  void set_window(int window) {
    Ring::set_window(window);
    sum_ = T(0);
  }
  void reset() {
    Ring::clear();
    sum_ = T(0);
  }
  T update(T x) {
    T evicted;
    if (Ring::push(x, &evicted)) sum_ -= evicted;
    sum_ += x;
    // A running sum drifts in float after many updates: recompute it once per window.
    if (Ring::wrapped()) {
      sum_ = T(0);
      for (int i = 0; i < Ring::count_; ++i) sum_ += Ring::values_[i];
    }
    return sum_ / T(Ring::count_);
  }
  T value() const { return Ring::count_ > 0 ? sum_ / T(Ring::count_) : T(0); }

 private:
  T sum_ = T(0);
};

// Not in the seed: the median of the last `window` values (fewer until that many arrived).
// A late detection (seed §13: about one reading in ten, several centimetres long) moves it
// not at all, where it shifts a mean by its share of the window. Same storage as the moving
// average; the median is taken over a sorted copy (a window is a handful of values).
template <class T, int kMaxWindow>
class MovingMedian : public RingWindow<T, kMaxWindow> {
  using Ring = RingWindow<T, kMaxWindow>;

 public:
  explicit MovingMedian(int window = kMaxWindow) { Ring::set_window(window); }
  void reset() { Ring::clear(); }
  T update(T x) {
    T evicted;
    Ring::push(x, &evicted);
    value_ = median();
    return value_;
  }
  T value() const { return value_; }

 private:
  T median() const {
    const int n = Ring::count_;
    T sorted[kMaxWindow];
    for (int i = 0; i < n; ++i) {
      const T x = Ring::values_[i];
      int j = i - 1;
      while (j >= 0 && sorted[j] > x) {
        sorted[j + 1] = sorted[j];
        --j;
      }
      sorted[j + 1] = x;
    }
    const int h = n / 2;
    return n % 2 ? sorted[h] : (sorted[h - 1] + sorted[h]) / T(2);
  }
  T value_ = T(0);
};

// Not in the seed: an alpha-beta tracker of one beacon's range and range rate, for gating.
// It predicts where the next reading should fall (range + rate·dt); a reading that arrives
// much later than predicted is a late detection or an echo (seed §13), one much earlier
// cannot be (nothing beats the direct path) but for noise. Only accepted readings update it.
template <class T>
class RangeTracker {
 public:
  RangeTracker(T alpha = T(0.5), T beta = T(0.2)) : alpha_(alpha), beta_(beta) {}
  void set_gains(T alpha, T beta) {
    alpha_ = alpha;
    beta_ = beta;
  }
  void reset() { count_ = 0; }
  // Starts at range z, rate 0, as if from `readings` readings (a median of three: 3).
  void start(T z, T t_s, int readings = 1) {
    range_ = z;
    rate_ = T(0);
    t_ = t_s;
    count_ = readings;
  }
  int count() const { return count_; }  // readings taken since it started
  T predict(T t_s) const { return range_ + rate_ * (t_s - t_); }
  T value() const { return range_; }  // the filtered range at the last reading
  void update(T z, T t_s) {
    const T dt = t_s - t_;
    const T predicted = range_ + rate_ * dt;
    const T innovation = z - predicted;
    range_ = predicted + alpha_ * innovation;
    if (dt > T(0)) rate_ += beta_ * innovation / dt;
    t_ = t_s;
    ++count_;
  }

 private:
  T alpha_, beta_;
  T range_ = T(0);
  T rate_ = T(0);
  T t_ = T(0);
  int count_ = 0;
};

// Seed eq. 27: S(0) = Y(0), S(k) = α·Y(k) + (1 − α)·S(k − 1), α in (0, 1]; a smaller α smooths
// more and lags more.
template <class T>
class Ema {
 public:
  explicit Ema(T alpha = T(0.5)) : alpha_(alpha) {}
  void set_alpha(T alpha) { alpha_ = alpha; }
  void reset() { started_ = false; }
  T update(T y) {
    s_ = started_ ? alpha_ * y + (T(1) - alpha_) * s_ : y;
    started_ = true;
    return s_;
  }
  T value() const { return s_; }
  bool started() const { return started_; }

 private:
  T alpha_;
  T s_ = T(0);
  bool started_ = false;
};

// Seed eqs. 28-32, a static-state Kalman filter with the gain corrected (SPEC §13):
//   K = P / (P + r);  x = x + K·(z − x);  P = (1 − K)·P;  then the prediction x stays, P += q.
// r is the measurement variance, q the process variance per update (how far the true distance
// may wander between two readings). Without reset(x0, p0) the first measurement starts it with
// x = z, P = r, followed by the prediction step.
template <class T>
class ScalarKalman {
 public:
  ScalarKalman(T q = T(1e-4), T r = T(1e-4)) : q_(q), r_(r) {}
  void set_noise(T q, T r) {
    q_ = q;
    r_ = r;
  }
  void reset() { started_ = false; }
  void reset(T x0, T p0) {
    x_ = x0;
    p_ = p0;
    started_ = true;
  }
  T update(T z) {
    if (!started_) {
      x_ = z;
      p_ = r_;
      k_ = T(1);
      started_ = true;
    } else {
      k_ = p_ / (p_ + r_);  // eq. 30, corrected
      x_ = x_ + k_ * (z - x_);  // eq. 28
      p_ = (T(1) - k_) * p_;    // eq. 31
    }
    p_ = p_ + q_;  // eqs. 29, 32: the state prediction is the estimate itself
    return x_;
  }
  T value() const { return x_; }
  bool started() const { return started_; }
  T gain() const { return k_; }        // of the last update
  T variance() const { return p_; }    // predicted, P(n+1, n)

 private:
  T q_;
  T r_;
  T x_ = T(0);
  T p_ = T(0);
  T k_ = T(0);
  bool started_ = false;
};

// One beacon's range filters: the one `filter` names smooths its ranges (kNone, kTrack and
// kMotion pass them through), and filtered() counts the readings it has averaged since it
// (re)started, up to what a settled fix needs.
template <class T, int kMaxWindow>
class RangeSmoother {
 public:
  void configure(int window, T ema_alpha, T kalman_q_m2, T kalman_r_m2) {
    moving_average_.set_window(window);
    moving_median_.set_window(window);
    ema_.set_alpha(ema_alpha);
    kalman_.set_noise(kalman_q_m2, kalman_r_m2);
  }
  // Empties the filters: nothing averaged, nothing settled.
  void restart() {
    moving_average_.reset();
    moving_median_.reset();
    ema_.reset();
    kalman_.reset();
    filtered_ = 0;
  }
  T update(RangeFilter filter, T x) {
    switch (filter) {
      case RangeFilter::kMovingAverage: return moving_average_.update(x);
      case RangeFilter::kMedian: return moving_median_.update(x);
      case RangeFilter::kEma: return ema_.update(x);
      case RangeFilter::kKalman: return kalman_.update(x);
      default: return x;
    }
  }
  // One more reading through the filter (or through the tracker, for kTrack).
  void count(int settle) {
    if (filtered_ < settle) ++filtered_;
  }
  int filtered() const { return filtered_; }

 private:
  MovingAverage<T, kMaxWindow> moving_average_;
  MovingMedian<T, kMaxWindow> moving_median_;
  Ema<T> ema_;
  ScalarKalman<T> kalman_;
  int filtered_ = 0;
};

}  // namespace sappo::core
