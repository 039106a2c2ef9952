// The scan pattern of a Livox Mid-70: two Risley prisms turning in opposite
// directions deflect the beam by r1 e^{i w1 t} + r2 e^{-i w2 t}, a rosette whose
// petals pass through the centre and reach the edge of a 70.4 degree circular
// field. With w1/w2 irrational the petals never retrace each other, so the
// longer the integration, the more of the field is covered (the Mid-70's
// "non-repetitive scanning").
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace flisp::sim {

struct RosetteParams {
  double field_of_view_deg = 70.4;  ///< full cone angle
  double point_rate_hz = 100000.0;
  double prism1_hz = 617.3;         ///< first prism's turns per second
  /// Second prism, against the first: 617.3 / golden ratio, as irrational a ratio as can be.
  double prism2_hz = 381.5;
  double prism_ratio = 0.5;         ///< r1 / (r1 + r2); 0.5: every petal passes through the centre
};

class RosettePattern {
 public:
  explicit RosettePattern(const RosetteParams& params) : params_(params) {}

  /// Unit direction of point `index` (counted from power-on) in the sensor
  /// frame: x along the optical axis, y left, z up.
  Eigen::Vector3f direction(uint64_t index) const;
  /// When point `index` is fired, after power-on [s].
  double time_of(uint64_t index) const { return static_cast<double>(index) / params_.point_rate_hz; }
  const RosetteParams& params() const { return params_; }

 private:
  RosetteParams params_;
};

}  // namespace flisp::sim
