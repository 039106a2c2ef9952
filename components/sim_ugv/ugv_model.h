// The simulated UGV: a skid-steered body on the tunnel floor driven by velocity
// setpoints (forward speed and yaw rate in base_link FLU).
//
// Plan-view motion (x, y, yaw) is integrated from the drive state; height, roll
// and pitch come from the floor under the four wheels (body_plane.h). The
// drive tracks commands within speed and acceleration limits; the yaw rate
// follows through a slow first-order lag with a rate limit, the paper's
// low-bandwidth retractable wheel arms. On water the wheels lose a fraction of
// their speed and the body drifts sideways at random. A move that would push
// the body deeper into a wall, gate or person is refused: the vehicle stops
// there and a collision is reported. docs/components/sim_ugv.md has the
// equations.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "components/sim_ugv/body_plane.h"
#include "components/sim_ugv/frame_differentiator.h"
#include "components/sim_ugv/terrain.h"

namespace flisp::sim {

struct UgvModelParams {
  double length_m = 1.2;
  double width_m = 0.8;
  double height_m = 1.0;
  double ground_clearance_m = 0.15;  ///< body spheres start this far above the floor plane
  double max_speed_mps = 1.5;        ///< forward
  double max_reverse_speed_mps = 0.5;
  double max_accel_mps2 = 0.5;  ///< speeding up
  double max_brake_mps2 = 1.5;  ///< slowing down (hold, timeout, lower setpoint)
  double max_yaw_rate_rps = 0.5;
  double steering_time_constant_s = 0.8;  ///< first-order lag of the yaw rate
  double steering_rate_limit_rps2 = 0.5;  ///< largest change of the yaw rate per second
  double command_timeout_s = 0.5;   ///< a setpoint older than this (by stamp) stops the vehicle
  double lateral_slip_ratio = 0.2;  ///< on water: sigma of the sideways drift per m/s and unit slip
  double lateral_slip_time_constant_s = 0.5;  ///< correlation time of that drift
  uint64_t seed = 1;
};

/// A velocity setpoint in base_link: forward speed and yaw rate.
struct UgvCommand {
  double forward_mps = 0.0;
  double yaw_rate_rps = 0.0;
  bool hold = false;     ///< brake to a stop and stay
  double stamp_s = 0.0;  ///< when it was issued; ages out after command_timeout_s
};

struct UgvState {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  BodyPlane body;  ///< z, roll, pitch, wheel slip under the vehicle
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< base_link origin, world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< base_link -> world
  double wheel_speed_mps = 0.0;    ///< what the wheels turn at (encoders; slip not seen)
  double yaw_rate_rps = 0.0;       ///< plan-view yaw rate of the drive
  double lateral_slip_mps = 0.0;   ///< sideways drift on water, base_link y
  bool stopped_by_command = true;  ///< hold, timed out or no setpoint yet
};

struct UgvCollision {
  double t_s = 0.0;
  std::string what;  ///< as WorldQueries: "wall", "floor", "gate <name>", "person <name>"
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double penetration_m = 0.0;
};

class UgvModel {
 public:
  /// At rest at plan position (x, y) with heading yaw, at time t. `terrain`
  /// must outlive the model.
  UgvModel(const UgvModelParams& params, const Terrain& terrain, double x_m, double y_m,
           double yaw_rad, double t_s);

  /// The latest setpoint; applies from the next step.
  void command(const UgvCommand& command);
  /// Advances by dt (> 0). Returns a collision when one begins: the first
  /// refused move after being clear of everything.
  std::optional<UgvCollision> step(double dt_s);

  const UgvState& state() const { return state_; }
  /// base_link velocity (world frame) and angular velocity (base_link), from
  /// the poses of the last steps.
  const FrameDifferentiator& motion() const { return motion_; }
  /// Spheres (centre in base_link, radius) standing in for the 1.2 x 0.8 x 1.0 body.
  const std::vector<Eigen::Vector4d>& body_spheres() const { return spheres_; }

 private:
  struct Pose {
    double x_m, y_m, yaw_rad;
    BodyPlane body;
  };
  void set_pose(const Pose& pose);
  std::optional<Contact> deepest_contact(const Pose& pose, double t_s, double inflate_m) const;

  UgvModelParams params_;
  const Terrain& terrain_;
  Footprint footprint_;
  std::vector<Eigen::Vector4d> spheres_;
  std::optional<UgvCommand> command_;
  UgvState state_;
  FrameDifferentiator motion_;
  std::mt19937_64 rng_;
  bool in_contact_ = false;
};

}  // namespace flisp::sim
