// SAPPO localization core: the few <math.h> functions and floating-point limits it uses,
// overloaded for float and double.
//
// The core includes only C headers (<math.h>, <float.h>, <stdint.h>), which every toolchain
// has, newlib's and avr-libc's included: a bare-metal C++ compiler without a C++ standard
// library builds it. The float overloads call the float functions (sqrtf, ...), so that a
// single-precision FPU never sees a double.
#pragma once

#include <float.h>
#include <math.h>
#include <stdint.h>

namespace sappo::core::math {

inline float sqrt(float x) { return ::sqrtf(x); }
inline double sqrt(double x) { return ::sqrt(x); }
inline float sin(float x) { return ::sinf(x); }
inline double sin(double x) { return ::sin(x); }
inline float cos(float x) { return ::cosf(x); }
inline double cos(double x) { return ::cos(x); }
inline float atan2(float y, float x) { return ::atan2f(y, x); }
inline double atan2(double y, double x) { return ::atan2(y, x); }
inline float tan(float x) { return ::tanf(x); }
inline double tan(double x) { return ::tan(x); }
inline float floor(float x) { return ::floorf(x); }
inline double floor(double x) { return ::floor(x); }
inline float exp(float x) { return ::expf(x); }
inline double exp(double x) { return ::exp(x); }
inline float log(float x) { return ::logf(x); }
inline double log(double x) { return ::log(x); }

template <class T>
struct limits;

template <>
struct limits<float> {
  static constexpr float epsilon() { return FLT_EPSILON; }
  static constexpr float max() { return FLT_MAX; }
  static constexpr float lowest() { return -FLT_MAX; }
  static constexpr float infinity() { return HUGE_VALF; }
  static constexpr float quiet_nan() { return NAN; }
};

template <>
struct limits<double> {
  static constexpr double epsilon() { return DBL_EPSILON; }
  static constexpr double max() { return DBL_MAX; }
  static constexpr double lowest() { return -DBL_MAX; }
  static constexpr double infinity() { return HUGE_VAL; }
  static constexpr double quiet_nan() { return static_cast<double>(NAN); }
};

}  // namespace sappo::core::math
