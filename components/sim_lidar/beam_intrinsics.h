// The beam geometry of an Ouster OS1-64: each beam's altitude and its azimuth
// offset from the encoder angle. Real units publish their own calibrated
// values (GET beam_intrinsics), so the model takes them as configuration; the
// defaults are the Gen-1 design values (docs/components/sim_lidar.md).
//
// Directions follow the LEGACY (firmware 1.x) LiDAR frame of Ouster's client:
// x towards encoder angle 0, z up, the encoder turning clockwise seen from
// above; beam b of measurement m points along
//   h = 2 pi m / columns + azimuth_b,  d = (cos alt_b cos h, -cos alt_b sin h, sin alt_b).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace flisp::sim {

struct BeamIntrinsics {
  std::vector<double> altitudes_deg;        ///< one per beam, beam 0 the highest
  std::vector<double> azimuth_offsets_deg;  ///< one per beam

  /// Gen-1 OS1-64 design values: altitudes +16.611 to -16.611 deg in 63 equal
  /// steps (Ouster's table, to 0.001 deg), azimuth offsets 3.164, 1.055,
  /// -1.055, -3.164 deg repeating.
  static BeamIntrinsics os1_64_gen1();

  std::size_t beams() const { return altitudes_deg.size(); }
  /// "" when usable, else what is wrong (sizes differ, angles outside +-90 / +-45 deg).
  std::string problem() const;
  /// Unit direction of `beam` at encoder angle `encoder_rad`, in the LiDAR frame.
  Eigen::Vector3d direction(std::size_t beam, double encoder_rad) const;
  /// Per beam, how many columns its row is shifted to destagger (as the 1.x
  /// driver's get_px_offset: round((max offset - offset) * columns / 360)), so
  /// destaggered column c of beam b is measurement (c + shift_b) mod columns.
  std::vector<int> destagger_shifts(int columns) const;
};

}  // namespace flisp::sim
