// A quadrotor as an offboard velocity controller sees it (PX4 in offboard
// mode): the commanded velocity is reached through a first-order response
// with acceleration and speed limits; without setpoints for a while it brakes
// and holds its position. The attitude follows from the acceleration (the
// thrust vector tilts), which is all the gimbal rig's sensors need to see.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/sim_world/world_queries.h"

namespace flisp::sim {

struct UavLimits {
  double horizontal_speed_mps = 5.0;   ///< PX4 MPC_XY_VEL_MAX, tunnel-inspection scale
  double up_speed_mps = 3.0;           ///< MPC_Z_VEL_MAX_UP
  double down_speed_mps = 1.5;         ///< MPC_Z_VEL_MAX_DN
  double horizontal_accel_mps2 = 3.0;  ///< MPC_ACC_HOR
  double vertical_accel_mps2 = 3.0;    ///< MPC_ACC_UP_MAX / MPC_ACC_DOWN_MAX
  double yaw_rate_radps = 1.0;
};

struct UavModelParams {
  UavLimits limits;
  double tau_s = 0.3;             ///< time constant of the velocity (and yaw-rate) response
  double hover_timeout_s = 1.0;   ///< no setpoint for this long: brake and hold position
  double radius_m = 0.35;         ///< collision sphere around the body centre
  double hold_gain_per_s = 1.0;   ///< position hold: velocity = gain * position error
  double disturbance_mps2 = 0.0;  ///< std. dev. of a gust acceleration (1 s correlation); 0: none
  uint64_t seed = 1;              ///< of the gusts
  double max_substep_s = 0.01;    ///< step() integrates in pieces no longer than this
};

struct UavSetpoint {
  enum class Frame { kWorld, kBody };
  Frame frame = Frame::kWorld;
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();  ///< world ENU, or body FLU rotated by yaw
  double yaw_rate_radps = 0.0;
  bool hold = false;  ///< stop and hold position
};

struct UavState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< world [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< world [m/s]
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< world, of the last substep [m/s^2]
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  bool crashed = false;
};

/// Deepest contact of a sphere (centre, radius) at time t, as WorldQueries::sphere_contact.
using ContactFn =
    std::function<std::optional<Contact>(const Eigen::Vector3d& centre, double radius_m, double t_s)>;

class UavModel {
 public:
  /// Hovering at `position` with `yaw_rad`, as if a hold had just been commanded.
  UavModel(const UavModelParams& params, const Eigen::Vector3d& position, double yaw_rad,
           ContactFn contact);

  /// A setpoint received at time t_s; it is followed until hover_timeout_s passes without another.
  void command(const UavSetpoint& setpoint, double t_s);

  /// Advances the model by dt_s, ending at time t_s. Returns the contact when a
  /// contact episode begins (the first substep touching something after one that
  /// did not). The first contact crashes the UAV: it stops where it is and
  /// ignores setpoints from then on.
  std::optional<Contact> step(double dt_s, double t_s);

  const UavState& state() const { return state_; }
  /// Whether the last step hovered (timeout, hold, or never commanded).
  bool hovering() const { return hovering_; }
  /// Body (FLU) to world: yaw, with the body z axis along the thrust (acceleration + gravity).
  Eigen::Quaterniond orientation() const;

 private:
  std::optional<Contact> substep(double dt_s, double t_s);
  Eigen::Vector3d desired_velocity(double t_s);
  Eigen::Vector3d limit_velocity(Eigen::Vector3d v) const;
  Eigen::Vector3d limit_acceleration(Eigen::Vector3d a) const;

  UavModelParams params_;
  ContactFn contact_;
  UavState state_;
  UavSetpoint setpoint_;
  std::optional<double> setpoint_time_s_;  ///< none: never commanded
  std::optional<Eigen::Vector3d> hold_position_;
  bool hovering_ = true;
  bool in_contact_ = false;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace flisp::sim
