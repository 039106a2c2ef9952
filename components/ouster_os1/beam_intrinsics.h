// The beam geometry an Ouster sensor reports as its beam intrinsics: per beam
// the altitude and the azimuth offset from the encoder angle, and the offset
// of the beams' origin from the LiDAR origin. Real units publish calibrated
// values; the defaults are the Gen-1 OS1-64 design values (formats.md).
//
// XYZ follows Ouster's documented model (software user manual, "Lidar Range to
// XYZ"), in the LiDAR frame (x towards encoder angle 0, z up), for pixel of
// beam b in measurement m of W columns with range r:
//   theta_e = 2 pi (1 - m / W),  theta_a = -2 pi azimuth_b / 360,  phi = 2 pi altitude_b / 360
//   x = (r - n) cos(theta_e + theta_a) cos(phi) + n cos(theta_e)
//   y = (r - n) sin(theta_e + theta_a) cos(phi) + n sin(theta_e)
//   z = (r - n) sin(phi)
// with n = lidar_origin_to_beam_origin_mm. Firmware 1.x reports no n and its
// client places every beam at the origin (n = 0, the default), as the
// simulator (components/sim_lidar) does; firmware 2.x OS1 units report 12.163 mm.
#pragma once

#include <string>
#include <vector>

namespace flisp::ouster {

struct BeamIntrinsics {
  std::vector<double> altitudes_deg;        ///< one per beam, beam 0 the highest
  std::vector<double> azimuth_offsets_deg;  ///< one per beam
  double lidar_origin_to_beam_origin_mm = 0.0;

  /// Gen-1 OS1-64 design values: altitudes +16.611 to -16.611 deg (Ouster's 1.x
  /// table, about 63 equal steps to 0.001 deg), azimuth offsets 3.164, 1.055,
  /// -1.055, -3.164 deg repeating, n = 0.
  static BeamIntrinsics os1_64_gen1();

  std::size_t beams() const { return altitudes_deg.size(); }
  /// "" when usable with LEGACY packets (64 beams), else what is wrong.
  std::string problem() const;
  /// Per beam, how many columns its row is shifted to destagger (the 1.x
  /// client's get_px_offset: round((max offset - offset) * columns / 360)), so
  /// destaggered column c of beam b is measurement (c + shift_b) mod columns.
  std::vector<int> destagger_shifts(int columns) const;
};

}  // namespace flisp::ouster
