// SAPPO localization core: from a time of flight to a horizontal distance.
//
//   tof_us ──(− latency)──► flight time ──(× c(T, RH))──► slant between the transducers
//          ──(eq. 14)──► horizontal distance between the transducers
//
// The apothem correction that turns the transducer distance into a centre-to-centre distance
// is in apothem.hpp. Models and sources: docs/firmware.md.
#pragma once

#include "sappo/core/scalar.hpp"

namespace sappo::core {

// Speed of sound in dry air, m/s: c = 331.3·sqrt(1 + T/273.15) (SPEC §2; 343.2 m/s at 20 °C).
template <class T>
T speed_of_sound(T temperature_c) {
  return T(331.3) * math::sqrt(T(1) + temperature_c / T(273.15));
}

// Cramer's (1993) speed of sound in humid air, m/s, at temperature t (°C), relative humidity
// rh (%), pressure p (Pa) and CO2 mole fraction xc; the water-vapour mole fraction uses Davis'
// (1992) saturation pressure and enhancement factor. Valid 0..30 °C, 75..102 kPa, 0..6 % water.
template <class T>
T cramer_speed_of_sound(T t, T rh, T p = T(101325), T xc = T(0.0004)) {
  const T tk = t + T(273.15);
  const T psv = math::exp(T(1.2811805e-5) * tk * tk - T(1.9509874e-2) * tk + T(34.04926034) -
                         T(6.3536311e3) / tk);
  const T f = T(1.00062) + T(3.14e-8) * p + T(5.6e-7) * t * t;
  const T xw = rh / T(100) * f * psv / p;
  return T(331.5024) + T(0.603055) * t - T(0.000528) * t * t +
         (T(51.471935) + T(0.1495874) * t - T(0.000782) * t * t) * xw +
         (T(-1.82e-7) + T(3.73e-8) * t - T(2.93e-10) * t * t) * p +
         (T(-85.20931) - T(0.228525) * t + T(5.91e-5) * t * t) * xc - T(2.835149) * xw * xw -
         T(2.15e-13) * p * p + T(29.179762) * xc * xc + T(0.000486) * xw * p * xc;
}

// Speed of sound with humidity: the dry formula scaled by Cramer's humid/dry ratio at the same
// temperature, so that 0 % gives exactly speed_of_sound(T) and the tool's figures stay those of
// SPEC §2 (20 °C, 50 % RH: 343.84 m/s, +0.63 m/s).
template <class T>
T speed_of_sound(T temperature_c, T humidity_pct) {
  return speed_of_sound(temperature_c) * cramer_speed_of_sound(temperature_c, humidity_pct) /
         cramer_speed_of_sound(temperature_c, T(0));
}

// The speed of sound at a reading's temperature, worked out again only when the temperature
// changes: the humid formula takes a few exponentials, and a cycle's readings share one air.
template <class T>
class SpeedOfSound {
 public:
  explicit SpeedOfSound(T humidity_pct = T(-1)) : humidity_pct_(humidity_pct) {}
  T at(T temperature_c) {
    if (!(temperature_c == temperature_c_)) {
      temperature_c_ = temperature_c;
      speed_ = humidity_pct_ >= T(0) ? speed_of_sound(temperature_c, humidity_pct_) : speed_of_sound(temperature_c);
    }
    return speed_;
  }

 private:
  T humidity_pct_;  // negative: not known, the dry-air formula
  T temperature_c_ = math::limits<T>::quiet_nan();
  T speed_ = T(0);
};

// Slant distance between the two transducers: the flight time after subtracting the beacon's
// sync-detection latency (seed §8), times the speed of sound.
template <class T>
T slant_from_flight_m(T tof_us, T latency_us, T speed_mps) {
  return (tof_us - latency_us) * speed_mps * T(1e-6);
}

// Height projection, seed eq. 14 generalised: b = sqrt(a² − c²) with a the measured slant and
// c = z_beacon − z_emitter (0.25 m by default). Returns false when the slant is shorter than
// the height difference (impossible but for noise); *horizontal_m is then 0.
template <class T>
bool project_to_floor(T slant_m, T dh_m, T* horizontal_m) {
  const T b2 = (slant_m - dh_m) * (slant_m + dh_m);
  if (!(b2 >= T(0))) {
    *horizontal_m = T(0);
    return false;
  }
  *horizontal_m = math::sqrt(b2);
  return true;
}

// The inverse of the measurement model, for simulators and tests: the time of flight a beacon
// reports when the horizontal distance between the two transducers is horizontal_m.
template <class T>
T flight_from_horizontal_us(T horizontal_m, T dh_m, T latency_us, T speed_mps) {
  return math::sqrt(horizontal_m * horizontal_m + dh_m * dh_m) / speed_mps * T(1e6) + latency_us;
}

}  // namespace sappo::core
