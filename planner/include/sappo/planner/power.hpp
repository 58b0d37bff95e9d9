// The power model of a battery beacon: its standby and active currents and its battery life.
#pragma once

#include "sappo/geometry/result.hpp"

namespace sappo::planner {

// Battery beacons (seed §10.4-10.5). The seed gives the ATmega328 currents and the schedule;
// the radio and receiver currents are the parts' datasheet figures; the pack and the daily
// use are assumptions the user can change.
struct PowerModel {
  double power_down_mA = 0.03;           // ATmega328 power-down, external crystal (seed Table 1)
  double mcu_awake_mA = 12.0;            // ATmega328 idle at 16 MHz while listening (seed Table 1)
  double radio_rx_mA = 13.5;             // nRF24L01 receiving (datasheet)
  double receiver_mA = 15.0;             // one HC-SR04 receiver board powered (datasheet)
  double wake_period_s = 5.0;            // seed §10.5: wake every 5 s
  double listen_s = 0.1;                 //   and listen for 100 ms
  double battery_mAh = 2000.0;           // assumption: an AA pack
  double active_minutes_per_day = 30.0;  // assumption: time a robot works in reach per day

  double standby_mA() const;                // sleeping with the 5 s / 100 ms schedule
  double active_mA(int transducers) const;  // awake and measuring
  double life_days(int transducers, double minutes_per_day) const;
  bool IsValid(geometry::FieldError* error) const;
};

}  // namespace sappo::planner
