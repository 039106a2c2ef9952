#pragma once

#include <cmath>

namespace flisp::control {

/// Angle wrapped to (-pi, pi].
inline double wrap_angle(double rad) {
  const double wrapped = std::remainder(rad, 2.0 * M_PI);
  return wrapped <= -M_PI ? wrapped + 2.0 * M_PI : wrapped;
}

}  // namespace flisp::control
