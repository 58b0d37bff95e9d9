// SAPPO localization core: positions from horizontal ranges (seed §11.2).
//
// Two ranges: the intersection of two circles, both roots (seed eqs. 15-19 with the signs of
// SPEC §13). Three or more: weighted least squares, Σ wᵢ(|x − pᵢ| − rᵢ)², solved by
// Levenberg-Marquardt from the closed-form start of seed eqs. 4-9 (subtracting the first circle
// from the others leaves linear equations). Like Ceres' tiny_solver: fixed-size 2×2 algebra,
// no allocation, a summary with the termination reason, the costs and the covariance.
#pragma once


#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

// ---- two circles ------------------------------------------------------------------------------

enum class CircleCase : uint8_t {
  kTwoPoints,   // the circles cross: two roots, mirror images across the line of centres
  kTangent,     // they touch (within the tolerance): one root, given twice
  kApart,       // too far apart to meet
  kNested,      // one inside the other
  kConcentric,  // same centre: no direction to solve along
};

template <class T>
struct CircleIntersection {
  CircleCase kind = CircleCase::kConcentric;
  // kTwoPoints: roots[0] is to the left of c1→c2, roots[1] to the right. Otherwise both hold
  // the point on the line of centres that splits the gap between the circles.
  Vec2<T> roots[2];
  T gap_m = T(0);  // by how much the circles miss each other (kApart, kNested), else 0
};

// Circles (c1, r1) and (c2, r2). Roots closer together than 2·tangent_tolerance_m count as one
// (kTangent). Relative to c1 and without normalising c2 − c1: with D² = |c2 − c1|², the roots
// are c1 + (a'·(c2 − c1) ± h'·perp(c2 − c1)) / D², where a' = (D² + r1² − r2²)/2 and
// 4h'² = ((r1 + r2)² − D²)(D² − (r1 − r2)²) (Heron's product, free of cancellation): one square
// root and one division, which is what a two-beacon fix costs.
template <class T>
CircleIntersection<T> intersect_circles(Vec2<T> c1, T r1, Vec2<T> c2, T r2,
                                        T tangent_tolerance_m = T(0)) {
  CircleIntersection<T> out;
  const Vec2<T> d = c2 - c1;
  const T d2 = squared_norm(d);
  if (!(d2 > T(0))) {
    out.kind = CircleCase::kConcentric;
    out.roots[0] = out.roots[1] = c1;
    return out;
  }
  const T sum = r1 + r2;
  const T diff = r1 - r2;
  if (d2 > sum * sum || d2 < diff * diff) {
    // No crossing: the point on the line of centres in the middle of the gap.
    const T dist = math::sqrt(d2);
    T along;
    // Decided on the squares, as above: in float the root of d2 can round to sum itself.
    if (d2 > sum * sum) {
      out.kind = CircleCase::kApart;
      out.gap_m = dist > sum ? dist - sum : T(0);
      along = r1 + out.gap_m / T(2);
    } else {
      out.kind = CircleCase::kNested;
      out.gap_m = (diff > T(0) ? diff : -diff) - dist;
      along = diff > T(0) ? r1 - out.gap_m / T(2) : -(r1 + out.gap_m / T(2));
    }
    out.roots[0] = out.roots[1] = c1 + (along / dist) * d;
    return out;
  }
  const T inv = T(1) / d2;
  const T a = (d2 + sum * diff) / T(2);                  // along·D
  const T q = (sum * sum - d2) * (d2 - diff * diff);      // (2·h·D)², ≥ 0 here
  const T h = math::sqrt(q > T(0) ? q : T(0)) / T(2);      // h·D
  const Vec2<T> base = c1 + (a * inv) * d;
  if (h * h > tangent_tolerance_m * tangent_tolerance_m * d2 && h > T(0)) {
    const Vec2<T> offset = (h * inv) * Vec2<T>{-d.y, d.x};
    out.kind = CircleCase::kTwoPoints;
    out.roots[0] = base + offset;
    out.roots[1] = base - offset;
    return out;
  }
  out.kind = CircleCase::kTangent;
  out.roots[0] = out.roots[1] = base;
  return out;
}

// ---- least squares ----------------------------------------------------------------------------

// One horizontal range: the beacon's position, the measured centre-to-centre distance, and
// its weight, the inverse of the range's variance (1/m²), so that the covariance comes out in m².
template <class T>
struct RangeObservation {
  Vec2<T> beacon;
  T range_m = T(0);
  T weight = T(1);
};

// A symmetric 2×2 matrix [xx xy; xy yy].
template <class T>
struct Sym2 {
  T xx = T(0);
  T xy = T(0);
  T yy = T(0);
  T det() const { return xx * yy - xy * xy; }
  T trace() const { return xx + yy; }
  // Three σ of the position it is the covariance of: 3·sqrt(trace), 0 when that is not positive.
  T three_sigma() const { return trace() > T(0) ? T(3) * math::sqrt(trace()) : T(0); }
  // Inverse; false (and infinities) when singular relative to its scale.
  bool invert(Sym2* out) const {
    const T d = det();
    const T scale = trace() * trace();
    if (!(d > scale * math::limits<T>::epsilon() * T(16))) {
      const T inf = math::limits<T>::infinity();
      *out = {inf, T(0), inf};
      return false;
    }
    const T inv = T(1) / d;
    *out = {yy * inv, -xy * inv, xx * inv};
    return true;
  }
};

template <class T>
struct SolverOptions {
  int max_iterations = 20;
  // Stop when a step is shorter than parameter_tolerance·(|x − p₀| + parameter_tolerance),
  // p₀ the first beacon: sqrt(ε) gives close to full precision in two more quadratic steps.
  T parameter_tolerance = math::sqrt(math::limits<T>::epsilon());
  // Stop when the gradient's largest component falls below this, in cost units per metre.
  T gradient_tolerance = T(0);
  T initial_lambda = T(1e-4);  // Levenberg-Marquardt damping, relative to diag(JᵀWJ)

  bool IsValid(const char** error) const {
    const char* why = nullptr;
    if (max_iterations < 1) why = "max_iterations: must be >= 1";
    else if (!(parameter_tolerance >= T(0))) why = "parameter_tolerance: must be >= 0";
    else if (!(gradient_tolerance >= T(0))) why = "gradient_tolerance: must be >= 0";
    else if (!(initial_lambda >= T(0))) why = "initial_lambda: must be >= 0";
    if (error) *error = why;
    return why == nullptr;
  }
};

enum class SolverStatus : uint8_t {
  kConverged,           // a step or the gradient fell below its tolerance
  kMaxIterations,       // stopped by max_iterations; the position is the best found
  kSingular,            // the ranges do not fix a point (all beacons on one line through it…)
  kTooFewObservations,  // fewer than two
};

template <class T>
struct SolverSummary {
  SolverStatus status = SolverStatus::kTooFewObservations;
  int iterations = 0;
  T initial_cost = T(0);  // ½ Σ wᵢ rᵢ² at the start
  T final_cost = T(0);    // and at the solution
  Sym2<T> covariance;     // (JᵀWJ)⁻¹ at the solution, m², infinite when singular
  bool usable() const {
    return status == SolverStatus::kConverged || status == SolverStatus::kMaxIterations;
  }
};

namespace detail {

// Cost, gradient Jᵀ W f and Gauss-Newton matrix JᵀWJ at y (relative to the reference beacon).
template <class T>
T evaluate_ranges(const RangeObservation<T>* obs, int n, Vec2<T> ref, Vec2<T> y, Vec2<T>* g,
                  Sym2<T>* a) {
  T cost = T(0);
  *g = {T(0), T(0)};
  *a = {};
  for (int i = 0; i < n; ++i) {
    const Vec2<T> d = y - (obs[i].beacon - ref);
    const T dist = norm(d);
    const T res = dist - obs[i].range_m;
    const T w = obs[i].weight;
    cost += w * res * res;
    if (dist > T(0)) {
      const Vec2<T> j = (T(1) / dist) * d;
      g->x += w * j.x * res;
      g->y += w * j.y * res;
      a->xx += w * j.x * j.x;
      a->xy += w * j.x * j.y;
      a->yy += w * j.y * j.y;
    }
  }
  return cost / T(2);
}

template <class T>
T max_abs(Vec2<T> v) {
  const T ax = v.x < T(0) ? -v.x : v.x;
  const T ay = v.y < T(0) ? -v.y : v.y;
  return ax > ay ? ax : ay;
}

}  // namespace detail

// The closed-form start (seed eqs. 4-9, in the plane, for any n ≥ 3): subtracting circle 0 from
// circle i gives 2(pᵢ − p₀)·(x − p₀) = r₀² − rᵢ² + |pᵢ − p₀|², solved in the least-squares sense.
// Returns false when the beacons are (nearly) collinear: then the perpendicular to their line
// is not determined linearly. *conditioning is det/trace² of the normal matrix (0..¼).
template <class T>
bool linearized_position(const RangeObservation<T>* obs, int n, Vec2<T>* position,
                         T* conditioning = nullptr) {
  if (n < 3) return false;
  const Vec2<T> ref = obs[0].beacon;
  const T r0 = obs[0].range_m;
  Sym2<T> m;
  Vec2<T> rhs;
  for (int i = 1; i < n; ++i) {
    const Vec2<T> q = obs[i].beacon - ref;
    const T b = (r0 * r0 - obs[i].range_m * obs[i].range_m + squared_norm(q)) / T(2);
    m.xx += q.x * q.x;
    m.xy += q.x * q.y;
    m.yy += q.y * q.y;
    rhs.x += q.x * b;
    rhs.y += q.y * b;
  }
  const T tr = m.trace();
  const T cond = tr > T(0) ? m.det() / (tr * tr) : T(0);
  if (conditioning) *conditioning = cond;
  // Below 1e-4 the beacons lie within about 1 % of their spread from one line.
  if (!(cond > T(1e-4))) return false;
  Sym2<T> inv;
  if (!m.invert(&inv)) return false;
  *position = ref + Vec2<T>{inv.xx * rhs.x + inv.xy * rhs.y, inv.xy * rhs.x + inv.yy * rhs.y};
  return true;
}

// Levenberg-Marquardt on the weighted range residuals, from *position (in: the start, out: the
// solution). Works relative to the first beacon for float precision.
template <class T>
SolverSummary<T> solve_ranges(const RangeObservation<T>* obs, int n, Vec2<T>* position,
                              const SolverOptions<T>& options = SolverOptions<T>()) {
  SolverSummary<T> summary;
  if (n < 2) return summary;
  const Vec2<T> ref = obs[0].beacon;
  Vec2<T> y = *position - ref;
  Vec2<T> g;
  Sym2<T> a;
  T cost = detail::evaluate_ranges(obs, n, ref, y, &g, &a);
  summary.initial_cost = cost;
  T lambda = options.initial_lambda;
  T nu = T(2);
  summary.status = SolverStatus::kMaxIterations;
  for (int it = 0; it < options.max_iterations; ++it) {
    summary.iterations = it + 1;
    if (detail::max_abs(g) <= options.gradient_tolerance) {
      summary.status = SolverStatus::kConverged;
      break;
    }
    // (JᵀWJ + λ·diag(JᵀWJ)) δ = −g
    Sym2<T> damped = a;
    damped.xx += lambda * a.xx;
    damped.yy += lambda * a.yy;
    const T det = damped.det();
    if (!(det > T(0))) {
      summary.status = SolverStatus::kSingular;
      break;
    }
    const Vec2<T> step{(-damped.yy * g.x + damped.xy * g.y) / det,
                       (damped.xy * g.x - damped.xx * g.y) / det};
    const T step_norm = norm(step);
    if (step_norm <= options.parameter_tolerance * (norm(y) + options.parameter_tolerance)) {
      summary.status = SolverStatus::kConverged;
      break;
    }
    Vec2<T> g_new;
    Sym2<T> a_new;
    const Vec2<T> y_new = y + step;
    const T cost_new = detail::evaluate_ranges(obs, n, ref, y_new, &g_new, &a_new);
    // Predicted decrease of the quadratic model: −δᵀg − ½δᵀAδ.
    const T a_step_x = a.xx * step.x + a.xy * step.y;
    const T a_step_y = a.xy * step.x + a.yy * step.y;
    const T predicted = -(step.x * g.x + step.y * g.y) -
                        (step.x * a_step_x + step.y * a_step_y) / T(2);
    const T actual = cost - cost_new;
    if (actual > T(0)) {
      y = y_new;
      g = g_new;
      a = a_new;
      cost = cost_new;
      // Nielsen's rule, as in tiny_solver.
      const T rho = predicted > T(0) ? actual / predicted : T(1);
      const T t = T(2) * rho - T(1);
      const T shrink = T(1) - t * t * t;
      lambda *= shrink > T(1) / T(3) ? shrink : T(1) / T(3);
      nu = T(2);
      if (cost == T(0)) {
        summary.status = SolverStatus::kConverged;
        break;
      }
    } else {
      lambda = (lambda > T(0) ? lambda : T(1e-9)) * nu;
      nu *= T(2);
    }
  }
  summary.final_cost = cost;
  if (!a.invert(&summary.covariance) && summary.status != SolverStatus::kSingular) {
    summary.status = SolverStatus::kSingular;
  }
  *position = ref + y;
  return summary;
}

// The covariance (JᵀWJ)⁻¹ of a position fixed by these ranges, without solving: for
// two-circle fixes, and for the Cramér-Rao bound. False (and infinities) when singular.
template <class T>
bool range_covariance(const RangeObservation<T>* obs, int n, Vec2<T> position, Sym2<T>* out) {
  Vec2<T> g;
  Sym2<T> a;
  const Vec2<T> ref = n > 0 ? obs[0].beacon : position;
  detail::evaluate_ranges(obs, n, ref, position - ref, &g, &a);
  return a.invert(out);
}

}  // namespace sappo::core
