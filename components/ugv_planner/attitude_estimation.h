// Stage 1 of the FLISP UGV planner (paper section IV-A-1, eq. 1-2): the LiDAR's
// attitude relative to the tunnel. Roll and pitch come from the accelerometer's
// specific force (a 6-axis IMU has no absolute yaw); yaw relative to the tunnel
// walls comes from wall normals; the tunnel cross-section (diameter, axis height)
// comes from the same wall points.
//
// Frames. LiDAR: x forward, y left, z up. Level: the LiDAR frame rotated so that z
// is up (against gravity), same heading. Aligned: the level frame turned about z by
// the yaw so that x runs along the tunnel axis; later stages bin along its x.
// All three share the LiDAR's origin.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"
#include "components/ugv_planner/stage_params.h"

namespace flisp::ugv {

/// Roll and pitch of the LiDAR from the accelerometer.
struct RollPitch {
  double roll_rad = 0.0;   ///< atan2(f_y, f_z)
  double pitch_rad = 0.0;  ///< atan2(-f_x, sqrt(f_y^2 + f_z^2))
  /// q_b: maps LiDAR coordinates to level coordinates, Ry(pitch) * Rx(roll).
  Eigen::Quaterniond level_from_lidar = Eigen::Quaterniond::Identity();
};

/// Roll and pitch from the specific force f (m/s^2, LiDAR frame; +9.81 on z when
/// level and at rest). Precondition: f passes check_specific_force().
RollPitch roll_pitch_from_specific_force(const Eigen::Vector3d& specific_force_mps2);

/// The wall points the attitude is estimated from: points of the levelled cloud
/// beside the sensor (|x| <= wall_crop_half_length_m) and above its horizontal
/// (elevation >= wall_crop_min_elevation_rad), up to the top of the field of view.
/// Organized scans are sampled on a grid of every 2nd row and 4th column;
/// unorganized clouds keep every point (their normals need the full density).
struct WallCrop {
  std::vector<Eigen::Vector3f> points_level;  ///< level frame
  std::vector<std::uint32_t> grid_index;      ///< row * cols + col; organized scans only
};
WallCrop crop_walls(const CloudView& cloud, const Eigen::Quaterniond& level_from_lidar,
                    const AttitudeParams& params);

/// A surface normal estimated at one crop point.
struct SurfaceNormal {
  Eigen::Vector3d normal_level;  ///< unit, level frame, flipped to y >= 0
  double curvature;              ///< lambda_0 / (lambda_0 + lambda_1 + lambda_2), 0 for a plane
  std::size_t crop_index;        ///< the crop point it was estimated at
};

/// Normals at up to wall_normal_samples crop points, evenly spread over the crop.
/// Organized scans use the grid window around each sample (no kd-tree); unorganized
/// clouds the normal_neighbours nearest crop points within normal_radius_m (a hash
/// grid). Every normal is flipped towards +y of the level frame, as the prototype's
/// viewpoint (3, 30, 0) did, so the walls on both sides add up instead of cancelling.
std::vector<SurfaceNormal> estimate_wall_normals(const CloudView& cloud, const WallCrop& crop,
                                                 const Eigen::Quaterniond& level_from_lidar,
                                                 const AttitudeParams& params);

/// Eq. (1): the yaw theta of the LiDAR relative to the tunnel from the wall normal
/// (level frame, pointing left). The paper's v is read as the backward tunnel axis,
/// v = z x n (the normal of the cross-section plane), so that
/// theta = pi - arccos([1 0 0]^T v) is 0 for a LiDAR looking along the tunnel;
/// arccos gives |theta|, the sign is that of v_y. Positive: the LiDAR is turned left
/// of the tunnel axis. Precondition: the normal has a horizontal component.
double yaw_from_wall_normal(const Eigen::Vector3d& wall_normal_level);

/// The wall normal and yaw from the normals: the wall_normals_used normals with the
/// lowest curvature are summed and normalised (the prototype's selection), among
/// the normals that agree on one wall direction (horizontal parts within 30 deg,
/// either sign): the direction most normals share, tried from the lowest-curvature
/// ones. A plane across the tunnel (a gate face) gives low-curvature normals along
/// the axis; summed with the walls' they would turn the yaw. Not valid (yaw 0) with
/// fewer than wall_min_normals normals or agreeing normals.
struct WallYaw {
  bool valid = false;
  double yaw_rad = 0.0;                                          ///< eq. (1); 0 when not valid
  Eigen::Vector3d wall_normal_level = Eigen::Vector3d::UnitY();  ///< summed, unit
  std::size_t normals_estimated = 0;
  std::size_t normals_used = 0;
  std::string reason;  ///< why not valid
};
WallYaw yaw_from_wall_normals(std::vector<SurfaceNormal> normals, const AttitudeParams& params);

/// Eq. (2): q_d, the rotation from LiDAR to aligned coordinates: q_b followed by the
/// turn [cos(theta/2), 0, 0, sin(theta/2)] about the level z axis. The paper writes
/// q_b (x) q_z; with Eigen's (Hamilton, active) product and q_b mapping LiDAR to level
/// coordinates the yaw about the gravity vertical applies after the levelling, so the
/// product is q_z * q_b. Both orders agree when roll and pitch are zero.
Eigen::Quaterniond fuse_yaw(const Eigen::Quaterniond& level_from_lidar, double yaw_rad);

/// The tunnel's circular cross-section in the aligned frame, fitted to the wall
/// crop projected on the aligned y-z plane: the algebraic circle fit with one pass
/// of outlier rejection; when that fails the checks (RMS, diameter, LiDAR inside),
/// a consensus fit (circle_fit.h) that leaves out the crop points off the walls —
/// a gate face across the tunnel, people, the UAV's or another vehicle's body.
struct TunnelCrossSection {
  bool valid = false;
  double centre_y_m = 0.0;  ///< tunnel axis, aligned frame (the LiDAR is at y = 0)
  double centre_z_m = 0.0;  ///< axis height above the LiDAR
  double radius_m = 0.0;
  double rms_m = 0.0;           ///< of the radial residuals of the inliers
  std::size_t points = 0;       ///< inliers used
  std::size_t crop_points = 0;  ///< crop points fitted
  /// The consensus fit gave the circle; crop_inliers (per crop point, 1 on the
  /// circle) says which points are wall.
  bool robust = false;
  std::vector<std::uint8_t> crop_inliers;
  std::string reason;  ///< why not valid
};
TunnelCrossSection fit_tunnel_cross_section(const WallCrop& crop, double yaw_rad,
                                            const AttitudeParams& params);

/// Everything stage 1 estimates.
struct AttitudeEstimate {
  RollPitch roll_pitch;
  WallYaw yaw;
  Eigen::Quaterniond aligned_from_lidar = Eigen::Quaterniond::Identity();  ///< q_d, eq. (2)
  TunnelCrossSection cross_section;
  double tunnel_diameter_m = 0.0;  ///< config's, or 2 * cross_section.radius_m
  bool diameter_estimated = false;
  std::size_t crop_points = 0;
};

/// Runs the whole stage. When the cross-section needed the consensus fit, the yaw
/// is estimated again from the normals at its wall points only, and the
/// cross-section refitted with it. Preconditions: the cloud passed check_cloud() and the
/// specific force check_specific_force(). Never throws on bad data: the parts it
/// could not estimate are marked not valid with a reason.
AttitudeEstimate estimate_attitude(const CloudView& cloud,
                                   const Eigen::Vector3d& specific_force_mps2,
                                   const AttitudeParams& params);

}  // namespace flisp::ugv
