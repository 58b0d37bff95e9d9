// What a plan tells people: plan.json (docs/spec.md §8), report.md for the installer, battery
// life, the bill of materials and the update rates the seed's two cycle algorithms allow.
#pragma once

#include "sappo/geometry/result.hpp"

#include <string>
#include <vector>

#include "sappo/geometry/plan_file.hpp"
#include "sappo/planner/planner.hpp"

namespace sappo::planner {

// Battery beacons (seed §10.4-10.5). The seed gives the ATmega328 currents and the schedule;
// the radio and receiver currents are the parts' datasheet figures; the pack and the daily
// use are assumptions the user can change.
struct PowerModel {
  double power_down_mA = 0.03;      // ATmega328 power-down, external crystal (seed Table 1)
  double mcu_awake_mA = 12.0;       // ATmega328 idle at 16 MHz while listening (seed Table 1)
  double radio_rx_mA = 13.5;        // nRF24L01 receiving (datasheet)
  double receiver_mA = 15.0;        // one HC-SR04 receiver board powered (datasheet)
  double wake_period_s = 5.0;       // seed §10.5: wake every 5 s
  double listen_s = 0.1;            //   and listen for 100 ms
  double battery_mAh = 2000.0;      // assumption: an AA pack
  double active_minutes_per_day = 30.0;  // assumption: time a robot works in reach per day

  double standby_mA() const;                    // sleeping with the 5 s / 100 ms schedule
  double active_mA(int transducers) const;      // awake and measuring
  double life_days(int transducers, double minutes_per_day) const;
  bool IsValid(geometry::FieldError* error) const;
};

// Update rate a room allows (seed §11.1): waiting out the echo gives a fixed cycle; waiting
// for every beacon's confirmation ends the cycle when the farthest hearing beacon answers.
struct UpdateRate {
  double echo_wait_hz = 0.0;
  double confirm_typical_hz = 0.0;  // median over the room's localizable cells
  double confirm_worst_hz = 0.0;    // the slowest localizable cell
};
inline constexpr double kReplySlot_ms = 0.5;  // assumption: one nRF24L01 reply with its ACK
// One entry per room, from the whole house's beacons.
std::vector<UpdateRate> update_rates(const PlanResult& plan);

struct PlanOutputs {
  std::string plan_json;
  std::string report_md;
  std::string beacons_json;
};

// Everything sappo plan writes about the plan itself (maps and firmware come from their own
// stages). `floorplan_file` is recorded as given; `tool_version` names the tool.
PlanOutputs plan_outputs(const PlanResult& plan, const std::string& floorplan_file,
                         const std::string& tool_version, const PowerModel& power);

// The PlanFile (as sappo-plan v1 reads back) for a result.
geometry::PlanFile plan_file(const PlanResult& plan, const std::string& floorplan_file,
                             const std::string& tool_version);

}  // namespace sappo::planner
