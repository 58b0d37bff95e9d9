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
//   filters.hpp        moving average, EMA, scalar Kalman (§13), range tracker
//   motion.hpp         the robot's motion filter (constant velocity, Kalman)
//   deployment.hpp     beacons, rooms, arrays: what the Localizer works in
//   localizer.hpp      one cycle of readings in, one fix out
#pragma once

#include "sappo/core/apothem.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/filters.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/localizer.hpp"
#include "sappo/core/motion.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/scalar.hpp"
#include "sappo/core/trilateration.hpp"
