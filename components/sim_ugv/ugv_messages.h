// The sim/ugv component's messages, made from the models' state: ground truth
// and drifting odometry (Odometry), IMU samples, tunnel progress, the true
// centreline ahead (Path) and collisions.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "components/sim_ugv/centreline_ahead.h"
#include "components/sim_ugv/imu_model.h"
#include "components/sim_ugv/ugv_model.h"
#include "components/sim_ugv/wheel_odometry.h"
#include "components/sim_world/world_queries.h"
#include "core/clock.h"
#include "flisp/msg/geometry.h"
#include "flisp/msg/imu.h"
#include "flisp/msg/path.h"
#include "flisp/msg/sim.h"
#include "flisp/msg/velocity.h"

namespace flisp::sim {

struct Frames {
  std::string world;
  std::string odom;
  std::string base;
  std::string imu;
};

/// The setpoint as the model takes it; base_link FLU (linear.x, angular.z).
UgvCommand to_command(const msg::VelocitySetpoint& setpoint);

/// Pose in `frames.world`, twist in base_link: what the simulated LiDAR
/// extrapolates its sweep with.
msg::Odometry ground_truth_message(const UgvModel& model, core::TimeNs stamp, const Frames& frames);
msg::Odometry odometry_message(const WheelOdometry& odometry, core::TimeNs stamp,
                               const Frames& frames);
msg::Imu imu_message(const ImuSample& sample, const ImuErrors& errors, core::TimeNs stamp,
                     const std::string& frame);
msg::TunnelProgress progress_message(const TunnelCoordinates& where, double yaw_rad,
                                     double length_m, core::TimeNs stamp, const Frames& frames);
msg::Path centreline_message(const std::vector<CentrelinePoint>& points, double requested_m,
                             core::TimeNs stamp, const Frames& frames);
msg::Collision collision_message(const UgvCollision& collision, core::TimeNs stamp,
                                 const Frames& frames);

}  // namespace flisp::sim
