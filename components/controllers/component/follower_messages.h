// Message conversions shared by the trajectory followers: poses to Eigen,
// paths into the odometry frame, trajectories to a Path for the monitor; and
// how both log their holds.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/trajectory/trajectory.h"
#include "core/clock.h"
#include "core/logger.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/path.h"

namespace flisp::control {

/// A rigid mount (e.g. base_link -> LiDAR), R = Rz(yaw) Ry(pitch) Rx(roll).
struct Mount {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  Eigen::Isometry3d transform() const;
};

Eigen::Isometry3d isometry_of(const msg::Pose& pose);
/// Yaw of a quaternion (rotation about z of the ZYX decomposition).
double yaw_of(const msg::Quaternion& q);

/// Non-empty (the reason) when the path says the vehicle must stop.
std::string path_problem(const msg::Path& path);

/// The path's positions mapped by `odom_from_path` (the odometry frame from
/// the path's frame at the path's stamp).
std::vector<Eigen::Vector3d> positions_in(const msg::Path& path, const Eigen::Isometry3d& odom_from_path);

/// The trajectory sampled every `step_s` as a Path in `frame_id`, stamped `stamp`.
msg::Path trajectory_path(const trajectory::Trajectory& trajectory, double step_s,
                          const std::string& frame_id, core::TimeNs stamp);

/// Logs a follower's change of hold from `previous` to `reason` ("" =
/// tracking): a warning for a new kind of hold (hold_kind(), not each tick its
/// age grows), a note when tracking resumes.
void log_hold_change(core::Logger& log, const std::string& previous, const std::string& reason);

}  // namespace flisp::control
