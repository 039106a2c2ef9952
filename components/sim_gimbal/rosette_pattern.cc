#include "components/sim_gimbal/rosette_pattern.h"

#include <cmath>

namespace flisp::sim {

Eigen::Vector3f RosettePattern::direction(uint64_t index) const {
  const double t = time_of(index);
  const double half = 0.5 * params_.field_of_view_deg * M_PI / 180.0;
  const double r1 = params_.prism_ratio * half;
  const double r2 = half - r1;
  // fmod keeps the phase accurate after hours of points.
  const double a1 = 2.0 * M_PI * std::fmod(params_.prism1_hz * t, 1.0);
  const double a2 = -2.0 * M_PI * std::fmod(params_.prism2_hz * t, 1.0);
  // The deflection in the field (angle off the axis, and its direction around it).
  const double dy = r1 * std::cos(a1) + r2 * std::cos(a2);
  const double dz = r1 * std::sin(a1) + r2 * std::sin(a2);
  const double off_axis = std::hypot(dy, dz);
  const double around = std::atan2(dz, dy);
  return Eigen::Vector3d(std::cos(off_axis), std::sin(off_axis) * std::cos(around),
                         std::sin(off_axis) * std::sin(around))
      .cast<float>();
}

}  // namespace flisp::sim
