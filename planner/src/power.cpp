#include "sappo/planner/power.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::planner {

double PowerModel::standby_mA() const {
  return power_down_mA + (mcu_awake_mA + radio_rx_mA) * listen_s / wake_period_s;
}

double PowerModel::active_mA(int transducers) const { return mcu_awake_mA + radio_rx_mA + receiver_mA * transducers; }

double PowerModel::life_days(int transducers, double minutes_per_day) const {
  const double active_h = minutes_per_day / 60.0;
  const double per_day = standby_mA() * (24.0 - active_h) + active_mA(transducers) * active_h;
  return battery_mAh / per_day;
}

bool PowerModel::IsValid(geometry::FieldError* error) const {
  if (!(battery_mAh > 0 && battery_mAh < 1e6)) {
    if (error)
      *error =
          geometry::FieldError{"battery_mAh", "must be in (0, 1000000) mAh, got " + geometry::general(battery_mAh)};
    return false;
  }
  if (!(active_minutes_per_day >= 0 && active_minutes_per_day <= 1440)) {
    if (error)
      *error = geometry::FieldError{"active_minutes_per_day",
                                    "must be in [0, 1440], got " + geometry::general(active_minutes_per_day)};
    return false;
  }
  return true;
}

}  // namespace sappo::planner
