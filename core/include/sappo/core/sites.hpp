// SAPPO localization core: what the Localizer works out once about each beacon's site.
//
// Its height above the robot's ring, its arc widened by the arc margin (where a root may
// lie), the hearing model's limits widened and narrowed by the hearing slack, its receivers'
// normals for the projected apothem, and which rooms are open (convex, no furniture: a path
// inside one needs no line-of-sight test). The Deployment stays the reference for every rule;
// these are its answers, cached and with the slack the Localizer judges noisy positions by.
#pragma once

#include "sappo/core/apothem.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

template <class T, class L>
class SiteModel {
 public:
  // The deployment must outlive the model and stay unchanged.
  SiteModel(const Deployment<T, L>& deployment, const LocalizerOptions<T>& options)
      : deployment_(&deployment), slack_(options.hearing_slack), arc_margin_(options.arc_margin_rad),
        beam_(deployment.hearing_model == HearingModel::kBeam) {
    receiver_apothem_ = deployment.receivers.apothem();
    ring_projected_apothem_ = deployment.ring.mean_projected_apothem();
    for (int r = 0; r < deployment.room_count() && r < L::kMaxRooms; ++r) room_open_[r] = deployment.room_is_open(r);
    for (int i = 0; i < deployment.beacon_count() && i < L::kMaxBeacons; ++i) {
      const BeaconSite<T>& b = deployment.beacon(i);
      Site& s = sites_[i];
      s.dh_m = b.z_m - deployment.emitter_z_m;
      s.normals = ReceiverNormals<T>(b.yaw_rad, b.arc_rad, b.transducers, options.arc_margin_rad);
      s.arc = ArcTest<T>(b.yaw_rad, b.arc_rad + T(2) * options.arc_margin_rad);
      // The hearing model's limits, widened (kept readings) and narrowed (echoes) by the slack.
      for (int v = 0; v < 2; ++v) {
        const T slack = v == 0 ? options.hearing_slack : -options.hearing_slack;
        HearingLimits& h = s.hearing[v];
        h.arc = ArcTest<T>(b.yaw_rad, b.arc_rad + T(2) * slack);
        const T range = b.range_m + slack;
        h.range2 = range * range;
        T lo = b.tilt_rad - b.cone_rad / T(2) - slack, hi = b.tilt_rad + b.cone_rad / T(2) + slack;
        const T rlo = deployment.emitter_tilt_rad - deployment.emitter_cone_rad / T(2) - slack;
        const T rhi = deployment.emitter_tilt_rad + deployment.emitter_cone_rad / T(2) + slack;
        if (rlo > lo) lo = rlo;
        if (rhi < hi) hi = rhi;
        elevation_distances(s.dh_m, lo, hi, &h.d_lo, &h.d_hi);
      }
    }
  }

  const Deployment<T, L>& deployment() const { return *deployment_; }
  // Beacon b's height above the robot's ring (eq. 14's Δh).
  T dh_m(int b) const { return sites_[b].dh_m; }
  // Whether the direction d from beacon b lies in its arc widened by the arc margin: where a
  // root may lie. Under the beam model a beacon hears beyond its arc (SPEC §14): there, where
  // its link margin is not negative with the arc margin as the slack.
  bool in_arc(int b, Vec2<T> d) const {
    if (beam_) return deployment_->link_margin_db(b, deployment_->beacon(b).position_m + d, arc_margin_) >= T(0);
    return sites_[b].arc.contains(d);
  }

  // Both apothems with the robot's heading and bearing unknown: the ring's mean projection
  // and the receiver's full apothem.
  T mean_apothems() const { return ring_projected_apothem_ + receiver_apothem_; }
  T ring_apothem() const { return ring_projected_apothem_; }

  // Both apothems projected on the line between beacon b and `robot`: the receiver's by the
  // deviation of its nearest receiver's normal, the ring's as its mean over the emitters'
  // sector (the heading unknown; apothem.hpp).
  T apothems_toward(int b, Vec2<T> robot) const {
    const Vec2<T> d = robot - deployment_->beacon(b).position_m;
    const T d2 = squared_norm(d);
    if (!(d2 > T(1e-6))) return ring_projected_apothem_ + receiver_apothem_;
    return ring_projected_apothem_ + receiver_apothem_ * sites_[b].normals.nearest_cos(d * (T(1) / math::sqrt(d2)));
  }

  // The slant between the transducers of beacon b and a robot `centre_m` away, centre to
  // centre on the floor (a direct path, or a bounce unfolded): the core's model of a flight.
  T slant_from_centres(int b, T centre_m) const {
    const T h = centre_m - ring_projected_apothem_ - receiver_apothem_;
    const T dh = sites_[b].dh_m;
    return math::sqrt((h > T(0) ? h * h : T(0)) + dh * dh);
  }

  // Deployment::hears() with the limits cached (the sector's; the beam's margin is worked out
  // each time) and widened (a kept reading's beacon may hear
  // the position) or narrowed (a dropped one must surely not, to call it an echo); a path
  // inside one open room needs no wall or obstacle test. room_of_p: the room p lies in, or -1.
  bool hears(int beacon, Vec2<T> p, int room_of_p, bool widened) const {
    const Site& s = sites_[beacon];
    const HearingLimits& h = s.hearing[widened ? 0 : 1];
    const BeaconSite<T>& b = deployment_->beacon(beacon);
    if (beam_) {
      if (!(deployment_->link_margin_db(beacon, p, widened ? slack_ : -slack_) >= T(0))) return false;
    } else {
      const Vec2<T> d = p - b.position_m;
      const T d2 = squared_norm(d);
      if (d2 + s.dh_m * s.dh_m > h.range2) return false;
      if (d2 < h.d_lo * h.d_lo || d2 > h.d_hi * h.d_hi) return false;
      if (!h.arc.contains(d)) return false;
    }
    if (room_of_p >= 0 && room_of_p == b.room && room_of_p < L::kMaxRooms && room_open_[room_of_p]) return true;
    // Line of sight has the slack too: a noisy position a few centimetres from the edge of a
    // shadow (a wall's end, a tall cabinet) may fall on either side of it. Widened, p is heard
    // when the path to it or to a point the slack away is clear; narrowed, only when all are.
    const bool clear = deployment_->clear_path(beacon, p);
    const T e = slack_;
    if (clear != widened && e > T(0)) {
      const Vec2<T> near[4] = {{p.x + e, p.y}, {p.x - e, p.y}, {p.x, p.y + e}, {p.x, p.y - e}};
      for (const Vec2<T>& q : near) {
        if (deployment_->clear_path(beacon, q) == widened) return widened;
      }
    }
    return clear;
  }

 private:
  struct HearingLimits {
    ArcTest<T> arc;
    T range2 = T(0);  // slant range, squared
    T d_lo = T(0);    // horizontal distances the vertical cones allow
    T d_hi = T(0);
  };
  struct Site {
    T dh_m = T(0);
    ReceiverNormals<T> normals;  // for the projected receiver apothem
    ArcTest<T> arc;
    HearingLimits hearing[2];  // [0] widened, [1] narrowed by hearing_slack
  };

  const Deployment<T, L>* deployment_;
  T slack_ = T(0);
  T arc_margin_ = T(0);
  bool beam_ = false;  // the deployment hears by the beam model
  T receiver_apothem_ = T(0);
  T ring_projected_apothem_ = T(0);  // the ring's, its mean over the emitters' sector
  Site sites_[L::kMaxBeacons];
  bool room_open_[L::kMaxRooms] = {};
};

}  // namespace sappo::core
