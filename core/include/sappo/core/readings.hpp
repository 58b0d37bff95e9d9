// SAPPO localization core: what goes into the Localizer (a Cycle of Readings) and what comes
// out (a Fix), and the cycle's bookkeeping between them: its clock and the readings that
// passed every check on their way to the fix (Observations).
#pragma once

#include "sappo/core/deployment.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"

namespace sappo::core {

// One beacon's report for this cycle.
template <class T>
struct Reading {
  int beacon = -1;          // index in the Deployment (plan order)
  T tof_us = T(0);          // as timed by the beacon: sync to burst, transducer to transducer
  T temperature_c = T(20);  // air temperature for this flight
};

template <class T>
struct Cycle {
  T t_s = T(0);  // time of the burst, seconds, increasing
  const Reading<T>* readings = nullptr;
  int count = 0;
  // The robot's heading (radians, counter-clockwise from +x), when it knows it: with a gap
  // between the ring's halves it picks each emitter's own modified apothem.
  bool has_heading = false;
  T heading_rad = T(0);
};

enum class FixStatus : uint8_t {
  kOk,               // position usable
  kNotConverged,     // least squares stopped at max_iterations; position usable
  kAmbiguous,        // both mirror roots possible and no last fix: position and alternative
  kTooFewReadings,   // fewer than two usable readings
  kNoIntersection,   // two circles miss by more than max_circle_gap_m
  kNoFeasibleRoot,   // neither root lies in a room and in both beacons' arcs
  kSingular,         // coincident beacons, or a degenerate least-squares problem
  kInvalidSetup,     // the Deployment or the options fail IsValid
  kPoorGeometry,     // a position, but HDOP above max_hdop: too uncertain to use or to gate by
  kContradicted,     // a position, but a reading left out of it is shorter than it allows
                     // (nothing arrives before the direct path) or, for two readings, longer
                     // than a late detection from a beacon that hears it; or the same two
                     // beacons gave it so contradicted (or ruled out) within fix_expiry_s; or
                     // the readings contradict each other; or it lies beyond the reach of a
                     // doubted last fix (doubt_s): an echo's; not usable
  kTentative,        // kMotion: the motion filter's position, but the filter (re)started
                     // fewer than motion_confirm_fixes fixes ago; not usable yet
  kUncertain,        // kMotion: the motion filter's position, but its own 1σ exceeds
                     // motion_max_sigma_m; not usable
};

// What chose between a position and its mirror image across the line of the beacons (two
// beacons, or beacons on one line), for the mirror lock (docs/firmware.md §5.3): evidence (the
// ranges themselves, or the mirror root where the robot cannot be or the beacons cannot hear
// it), or only the last fix's nearness, or nothing.
enum class MirrorBasis : uint8_t {
  kNone,         // no mirror choice: three or more beacons off one line, or no position
  kRanges,       // the readings rule the mirror root out (a third range, or the consistency check)
  kFeasibility,  // the mirror root lies off the navigable floor, out of the rooms or the arcs,
                 // or where the beacons cannot hear it
  kLastFix,      // both roots possible: the one nearer the last fix
  kUndecided,    // both possible and the last fix cannot tell (the roots close together), or
                 // the circles only touch (the robot on the beacons' line)
};

enum class ReadingStatus : uint8_t {
  kUsed,
  kUnknownBeacon,  // index outside the deployment
  kDuplicate,      // a second reading of one beacon in this cycle (the first counts)
  kInvalidTime,    // not finite, or not later than the beacon's latency
  kBelowHeight,    // slant shorter than the height difference
  kGated,          // farther from the last fix than the robot can have moved
  kInconsistent,   // longer than the other readings allow: an echo or a late detection
  kOffTrack,       // too far from its beacon's range track: a late detection or an echo
  kUntracked,      // its beacon's range track is starting (its first two readings): held
  kEcho,           // a wall bounce of the previous burst, timed before this burst's
                   // direct path (previous_burst_echoes): not used
};

template <class T, class L = DefaultLimits>
struct Fix {
  FixStatus status = FixStatus::kTooFewReadings;
  T t_s = T(0);
  Vec2<T> position;      // floor plan frame, metres; meaningful when usable() or kAmbiguous
  Vec2<T> alternative;   // the other root (two beacons or collinear ones), when has_alternative
  bool has_alternative = false;
  MirrorBasis mirror = MirrorBasis::kNone;  // what chose between position and alternative
  Sym2<T> covariance;    // m², Cramér-Rao for independent ranges of sigma_range_m
  T hdop = T(0);         // sqrt(trace(covariance)) / sigma_range_m
  int room = -1;         // room containing the position, -1 when none
  int used = 0;          // readings that went into the fix
  bool settled = true;   // every used reading's filter has settle_readings behind it
  int iterations = 0;    // least-squares iterations (0 for two beacons)
  T initial_cost = T(0);
  T final_cost = T(0);   // ½ Σ wᵢ rᵢ²: about (used − 2)/2 when the noise is as assumed
  int reading_count = 0;     // readings examined: min(count, Limits::kMaxReadings)
  int readings_dropped = 0;  // beyond Limits::kMaxReadings
  ReadingStatus reading_status[L::kMaxReadings] = {};
  T range_m[L::kMaxReadings] = {};  // corrected centre-to-centre horizontal range, if used

  bool usable() const { return status == FixStatus::kOk || status == FixStatus::kNotConverged; }
};

// The cycles as the Localizer counts them: the echo rules compare a cycle with the one
// before, and a tracker may hold readings only while cycles come often.
template <class T>
struct CycleClock {
  uint32_t number = 0;     // of the cycle being solved, from 1 (0: none yet)
  T t_s = T(0);            // its burst's time
  T previous_t_s = T(0);   // the cycle before it, when has_previous
  bool has_cycle = false;  // a cycle since the start or reset()
  bool has_previous = false;
  bool frequent = false;   // the cycle before came within filter_reset_s / 2

  void tick(T t, T filter_reset_s) {
    ++number;
    frequent = has_cycle && T(2) * (t - t_s) <= filter_reset_s;
    has_previous = has_cycle;
    previous_t_s = t_s;
    has_cycle = true;
    t_s = t;
  }
  void reset() {
    has_cycle = false;
    has_previous = false;
  }
};

// The cycle's readings that passed every check, as the solvers take them: slot j holds the
// range (centre to centre, apothems added) and its weight, the horizontal range before the
// apothems (to project them again), its beacon's index, whether that beacon's range track is
// new (kMotion), and which of the cycle's readings it is.
template <class T, class L>
struct Observations {
  int count = 0;
  RangeObservation<T> obs[L::kMaxReadings];
  T horizontal[L::kMaxReadings] = {};
  int index[L::kMaxReadings] = {};
  bool new_track[L::kMaxReadings] = {};
  int reading[L::kMaxReadings] = {};

  // Keeps the slots in `mask` (in order) and marks the others' readings in the fix
  // kInconsistent; n is the number of the cycle's readings the fix holds.
  void keep(unsigned mask, int n, Fix<T, L>* fix) {
    int k = 0;
    for (int j = 0; j < count; ++j) {
      if (mask & (1u << j)) {
        obs[k] = obs[j];
        horizontal[k] = horizontal[j];
        index[k] = index[j];
        new_track[k] = new_track[j];
        reading[k] = reading[j];
        ++k;
      } else if (reading[j] < n) {
        fix->reading_status[reading[j]] = ReadingStatus::kInconsistent;
        fix->range_m[reading[j]] = T(0);
      }
    }
    count = k;
  }
};

}  // namespace sappo::core
