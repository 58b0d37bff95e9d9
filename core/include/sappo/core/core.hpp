// SAPPO localization core, all of it: the code that turns beacons' times of flight into the
// robot's position, on the robot (T = float) and in the `sappo` tool (T = double).
//
// Header-only C++17; no heap, no exceptions, no RTTI, no I/O; depends only on the C headers
// <math.h>, <float.h> and <stdint.h>, so it needs no C++ standard library. docs/firmware.md
// describes the models and the API.
//
//   scalar.hpp         the math functions and limits, for float and double
//   geometry.hpp       Vec2, point in polygon, arcs
//   ranging.hpp        speed of sound, time of flight to slant, height projection (eq. 14)
//   apothem.hpp        the robot's ring and the beacons' arrays, apothem correction (§12)
//   trilateration.hpp  two-circle intersection, least squares with covariance (§11.2)
//   filters.hpp        moving average, median, EMA, scalar Kalman (§13), range tracker
//   motion.hpp         the robot's motion filter (constant velocity, Kalman)
//   floorplan.hpp      rooms, openings, furniture: line of sight, bounces, navigable region
//   deployment.hpp     beacons, rooms, arrays: what the Localizer works in
//   options.hpp        the Localizer's options, one struct per concern
//   readings.hpp       readings and cycles in, fixes out
//   sites.hpp          each beacon's hearing limits and apothems, worked out once
//   gate.hpp           the last fix and its gate (§11.1.2)
//   range_gate.hpp     each beacon's range track and its gate
//   echoes.hpp         echoes of the previous burst, the quiet cycle
//   roots.hpp          feasible roots and the mirror choice (§11.2)
//   solve.hpp          the cycle's position from its ranges
//   consistency.hpp    readings and silences that contradict a fix (§11.1.2)
//   motion_follow.hpp  the motion filter inside the Localizer
//   localizer.hpp      one cycle of readings in, one fix out
#pragma once

#include "sappo/core/apothem.hpp"
#include "sappo/core/consistency.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/echoes.hpp"
#include "sappo/core/filters.hpp"
#include "sappo/core/floorplan.hpp"
#include "sappo/core/gate.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/localizer.hpp"
#include "sappo/core/motion.hpp"
#include "sappo/core/motion_follow.hpp"
#include "sappo/core/options.hpp"
#include "sappo/core/range_gate.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/readings.hpp"
#include "sappo/core/roots.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/sites.hpp"
#include "sappo/core/solve.hpp"
#include "sappo/core/trilateration.hpp"
