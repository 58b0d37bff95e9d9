// SAPPO localization core: echoes of the previous burst, and the quiet cycle that avoids them.
//
// When the next burst goes as soon as every beacon has answered (the seed's confirmation
// cycle, §11.1.2), a wall bounce of the previous burst may still be in the air and reach a
// beacon before the new burst's direct path; the beacon times it. Such a reading is an echo
// (EchoOptions), told either by its flight since each burst or by where the walls bounce the
// previous burst to (Deployment::for_each_bounce). quiet_delay_s() picks a moment for the next
// burst at which no such bounce reaches a beacon.
#pragma once

#include "sappo/core/gate.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/sites.hpp"

namespace sappo::core {

template <class T, class L>
class EchoRules {
 public:
  // Without a position: beacon b's reading and its reading of the cycle before agree as the
  // flights of one bounce of the burst before each (the slant plus the path the previous
  // burst had gone before this one's sync), and not as direct ranges. Needs cycles whose
  // lengths differ: a random wait after the last reply. Called for every reading with a
  // valid slant: it remembers the reading for the next cycle's.
  bool echo_by_flight(int b, T slant, T c, const CycleClock<T>& clock, const LocalizerOptions<T>& o) {
    if (!o.previous_burst_echoes || !clock.has_previous) return false;
    Heard& h = heard_[b];
    const T dt = clock.t_s - clock.previous_t_s;
    const T since_echo = slant + c * dt;
    bool echo = false;
    if (h.cycle + 1 == clock.number && h.cycle != 0) {
      const T within = T(2) * o.gate_late_sigmas * o.sigma_range_m + o.top_speed() * dt;
      const T as_echo = since_echo - h.since, as_direct = slant - h.slant;
      echo = as_echo <= within && -as_echo <= within && !(as_direct <= within && -as_direct <= within);
    }
    h.cycle = clock.number;
    h.slant = slant;
    h.since = since_echo;
    return echo;
  }

  // With a position: whether beacon b's slant is where a wall bounce of the previous burst
  // arrives after this burst's sync, for a robot at `from` then (within `allowed`).
  static bool echo_by_bounce(int b, T slant, T c, Vec2<T> from, T allowed, const CycleClock<T>& clock,
                             const SiteModel<T, L>& sites, const LocalizerOptions<T>& o) {
    if (!o.previous_burst_echoes || !clock.has_previous || !(clock.t_s > clock.previous_t_s)) return false;
    const T head_start = c * (clock.t_s - clock.previous_t_s);  // the previous burst's path so far
    bool match = false;
    sites.deployment().for_each_bounce(b, from, [&](T unfolded) {
      const T arrival = sites.slant_from_centres(b, unfolded) - head_start;
      match = match || (arrival - slant <= allowed && slant - arrival <= allowed);
    });
    return match;
  }

  // The seed's confirmation cycle without its echoes; Localizer::quiet_delay_s() documents
  // it. c: the speed of sound; `last` a fix of the cycle, recent (the caller checks).
  static T quiet_delay_s(T ready_s, T latest_s, T c, const CycleClock<T>& clock, const LastFix<T>& last,
                         const SiteModel<T, L>& sites, const LocalizerOptions<T>& o) {
    const Deployment<T, L>& deployment = sites.deployment();
    const T margin = o.gate_margin_m + last.uncertainty_m() + o.top_speed() * (clock.t_s - last.t_s() + latest_s);
    const T before = clock.has_previous ? clock.t_s - clock.previous_t_s : T(-1);
    bool hears[L::kMaxBeacons] = {};
    T direct[L::kMaxBeacons] = {};  // slant flight, s
    for (int b = 0; b < deployment.beacon_count(); ++b) {
      hears[b] = deployment.hears(b, last.position(), o.hearing_slack);
      direct[b] = sites.slant_from_centres(b, norm(last.position() - deployment.beacon(b).position_m)) / c;
    }
    // A bounce of flight f of a burst `since` before the last one reaches beacon b between
    // the next sync and its direct path when the next burst goes in [f − since − direct − m,
    // f − since + m]: move past every such span until none holds the delay. At most 32
    // passes: no heap, no table of spans, only the bounces walked again.
    T t = ready_s;
    for (int pass = 0; pass < 32; ++pass) {
      bool moved = false;
      for (int b = 0; b < deployment.beacon_count(); ++b) {
        if (!hears[b]) continue;
        deployment.for_each_bounce(b, last.position(), [&](T unfolded) {
          const T flight = sites.slant_from_centres(b, unfolded) / c;
          for (int k = 0; k < 2; ++k) {
            const T since = k == 0 ? T(0) : before;
            if (since < T(0)) continue;
            const T lo = flight - since - direct[b] - margin / c, hi = flight - since + margin / c;
            if (lo <= t && t < hi) {
              t = hi;
              moved = true;
            }
          }
        });
      }
      if (!moved || !(t < latest_s)) return t < latest_s ? t : latest_s;
    }
    return latest_s;
  }

 private:
  struct Heard {
    uint32_t cycle = 0;  // the cycle of the beacon's last reading,
    T slant = T(0);      // its slant,
    T since = T(0);      // and the slant plus c times the time since the cycle before
  };
  Heard heard_[L::kMaxBeacons];
};

}  // namespace sappo::core
