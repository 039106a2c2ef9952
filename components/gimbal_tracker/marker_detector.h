// The UAV's ArUco marker in a camera frame (cv::aruco, OpenCV 4.6 contrib):
// its corners, and the marker's pose in the camera from solvePnP (IPPE for
// squares). Far away the marker is a few pixels a cell, too few for ArUco to
// read its bits; given where the tracker expects it, the detector crops
// around that pixel and enlarges the crop so that a cell spans several pixels.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/gimbal_tracker/camera_intrinsics.h"
#include "components/gimbal_tracker/mono_image.h"

namespace flisp::tracker {

struct MarkerDetectorParams {
  std::string dictionary = "DICT_4X4_50";  ///< one of aruco_dictionary_names()
  int marker_id = 7;
  double side_m = 0.20;  ///< black square (ArUco's markerLength)
  /// Width in marker cells of the white margin around the marker. Corner
  /// refinement windows stay inside it: a larger window snaps the corners to
  /// the plate's outer corners (docs/components/sim_gimbal.md, "For the tracker").
  int quiet_zone_cells = 2;
};

/// Where the tracker expects the marker: its centre pixel and side [px].
struct MarkerHint {
  Eigen::Vector2d centre_px;
  double side_px = 0.0;
};

struct MarkerObservation {
  std::array<Eigen::Vector2d, 4> corners_px;  ///< ArUco's order, full-image pixels
  Eigen::Vector2d centre_px;                  ///< crossing of the diagonals
  double side_px = 0.0;                       ///< mean side length
  /// camera_optical <- marker, the two IPPE solutions of the planar pose,
  /// best reprojection first (a small marker's pose is ambiguous: the second
  /// may be the true one, see the tracker's choice by predicted yaw).
  std::vector<Eigen::Isometry3d> camera_from_marker;
  std::vector<double> reprojection_error_px;
};

class MarkerDetector {
 public:
  /// Throws std::invalid_argument for an unknown dictionary or an id outside it.
  MarkerDetector(const MarkerDetectorParams& params, const CameraIntrinsics& camera);
  ~MarkerDetector();
  MarkerDetector(const MarkerDetector&) = delete;
  MarkerDetector& operator=(const MarkerDetector&) = delete;

  /// The marker with the configured id, searched in the crop around `hint`
  /// when there is one, then in the whole image if not found there and
  /// `whole_image` (a whole image costs ~50 times a crop).
  std::optional<MarkerObservation> detect(const MonoImageView& image,
                                          const std::optional<MarkerHint>& hint,
                                          bool whole_image = true) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::tracker
