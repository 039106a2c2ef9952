// The gimbal camera's picture of a dark tunnel: nothing but the UAV, its body
// a dark silhouette and its ArUco marker plate (lit by the rig's illuminator),
// on a near-black background with sensor noise. The tunnel itself is not
// drawn: unlit, it images at the background level. Occlusion is the caller's
// business (render() is told whether the UAV can be seen).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "components/sim_gimbal/camera_model.h"
#include "components/sim_gimbal/uav_appearance.h"

namespace flisp::sim {

struct RenderParams {
  CameraIntrinsics camera;
  UavAppearance uav;
  std::string dictionary = "DICT_4X4_50";  ///< one of aruco_dictionary_names()
  int marker_id = 7;
  /// White margin around the marker, in marker cells. Against the dark tunnel
  /// a 1-cell margin makes ArUco take the plate's outer edge for the marker's
  /// (the two contours are closer than minMarkerDistanceRate): 2 keeps them apart.
  int quiet_zone_cells = 2;
  double background_level = 8.0;  ///< grey levels 0..255
  double body_level = 22.0;
  double marker_black = 15.0;
  double marker_white = 170.0;
  double noise_sigma = 3.0;       ///< Gaussian, per pixel and frame
  uint64_t seed = 1;
};

/// Row-major 8-bit grey image, step = width.
struct MonoImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> data;
};

class CameraRenderer {
 public:
  /// Throws std::invalid_argument for an unknown dictionary or a marker id outside it.
  explicit CameraRenderer(const RenderParams& params);
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  /// Frame `frame_index` (it seeds the noise: the same index, the same image) seen
  /// from `world_from_camera_optical`, with the UAV at `world_from_uav` (none: not in view).
  MonoImage render(const Eigen::Isometry3d& world_from_camera_optical,
                   const std::optional<Eigen::Isometry3d>& world_from_uav,
                   uint64_t frame_index) const;


 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::sim
