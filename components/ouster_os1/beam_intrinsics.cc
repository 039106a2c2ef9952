#include "components/ouster_os1/beam_intrinsics.h"

#include <algorithm>
#include <cmath>

#include "components/ouster_os1/legacy_packet.h"

namespace flisp::ouster {

namespace {
// Ouster's 1.x client table (os1_util.cpp), +16.611 to -16.611 deg: not the
// equal steps rounded (15.557, not 15.556, for beam 2), so kept as published.
const double kGen1AltitudesDeg[64] = {
    16.611,  16.084,  15.557,  15.029,  14.502,  13.975,  13.447,  12.920,  12.393,  11.865,
    11.338,  10.811,  10.283,  9.756,   9.229,   8.701,   8.174,   7.646,   7.119,   6.592,
    6.064,   5.537,   5.010,   4.482,   3.955,   3.428,   2.900,   2.373,   1.846,   1.318,
    0.791,   0.264,   -0.264,  -0.791,  -1.318,  -1.846,  -2.373,  -2.900,  -3.428,  -3.955,
    -4.482,  -5.010,  -5.537,  -6.064,  -6.592,  -7.119,  -7.646,  -8.174,  -8.701,  -9.229,
    -9.756,  -10.283, -10.811, -11.338, -11.865, -12.393, -12.920, -13.447, -13.975, -14.502,
    -15.029, -15.557, -16.084, -16.611};
const double kGen1AzimuthPatternDeg[4] = {3.164, 1.055, -1.055, -3.164};
}  // namespace

BeamIntrinsics BeamIntrinsics::os1_64_gen1() {
  BeamIntrinsics beams;
  for (int b = 0; b < kPixelsPerColumn; ++b) {
    beams.altitudes_deg.push_back(kGen1AltitudesDeg[b]);
    beams.azimuth_offsets_deg.push_back(kGen1AzimuthPatternDeg[b % 4]);
  }
  return beams;
}

std::string BeamIntrinsics::problem() const {
  if (altitudes_deg.size() != static_cast<std::size_t>(kPixelsPerColumn)) {
    return std::to_string(altitudes_deg.size()) + " beam altitudes; a LEGACY OS1-64 packet has " +
           std::to_string(kPixelsPerColumn) + " beams";
  }
  if (azimuth_offsets_deg.size() != altitudes_deg.size()) {
    return std::to_string(altitudes_deg.size()) + " altitudes but " +
           std::to_string(azimuth_offsets_deg.size()) + " azimuth offsets";
  }
  for (std::size_t b = 0; b < beams(); ++b) {
    if (!(std::abs(altitudes_deg[b]) <= 90.0)) {
      return "altitude of beam " + std::to_string(b) + " outside [-90, 90] deg";
    }
    if (!(std::abs(azimuth_offsets_deg[b]) <= 45.0)) {
      return "azimuth offset of beam " + std::to_string(b) + " outside [-45, 45] deg";
    }
  }
  if (!(lidar_origin_to_beam_origin_mm >= 0.0 && lidar_origin_to_beam_origin_mm <= 100.0)) {
    return "lidar_origin_to_beam_origin_mm outside [0, 100] mm";
  }
  return "";
}

std::vector<int> BeamIntrinsics::destagger_shifts(int columns) const {
  const double max_offset =
      *std::max_element(azimuth_offsets_deg.begin(), azimuth_offsets_deg.end());
  std::vector<int> shifts;
  for (const double offset : azimuth_offsets_deg) {
    shifts.push_back(static_cast<int>(std::lround((max_offset - offset) * columns / 360.0)));
  }
  return shifts;
}

}  // namespace flisp::ouster
