#include "components/sim_ugv/ugv_model.h"

#include <algorithm>
#include <cmath>

namespace flisp::sim {
namespace {

double clamp_abs(double value, double limit) { return std::clamp(value, -limit, limit); }

// Spheres of the body's half-width along its length, their bottoms at the
// ground clearance: they cover the box except its edges and corners, which is
// close enough for walls, gates and people, and they never touch the floor the
// body stands on.
std::vector<Eigen::Vector4d> make_body_spheres(const UgvModelParams& p) {
  const double radius = std::min(p.width_m / 2.0, (p.height_m - p.ground_clearance_m) / 2.0);
  const double centre_z = p.ground_clearance_m + radius;
  const double half_span = std::max(0.0, p.length_m / 2.0 - radius);
  const int count = half_span > 0.0 ? static_cast<int>(std::ceil(2.0 * half_span / radius)) + 1 : 1;
  std::vector<Eigen::Vector4d> spheres;
  for (int i = 0; i < count; ++i) {
    const double x = count == 1 ? 0.0 : -half_span + 2.0 * half_span * i / (count - 1);
    spheres.emplace_back(x, 0.0, centre_z, radius);
  }
  return spheres;
}

}  // namespace

UgvModel::UgvModel(const UgvModelParams& params, const Terrain& terrain, double x_m, double y_m,
                   double yaw_rad, double t_s)
    : params_(params),
      terrain_(terrain),
      footprint_{params.length_m, params.width_m},
      spheres_(make_body_spheres(params)),
      rng_(params.seed) {
  state_.t_s = t_s;
  set_pose({x_m, y_m, yaw_rad, fit_body_plane_settled(terrain_, footprint_, x_m, y_m, yaw_rad)});
  motion_.reset(state_.position, state_.rotation);
}

void UgvModel::command(const UgvCommand& command) { command_ = command; }

void UgvModel::set_pose(const Pose& pose) {
  state_.x_m = pose.x_m;
  state_.y_m = pose.y_m;
  state_.yaw_rad = pose.yaw_rad;
  state_.body = pose.body;
  state_.position = Eigen::Vector3d(pose.x_m, pose.y_m, pose.body.z_m);
  state_.rotation = body_rotation(pose.yaw_rad, pose.body.pitch_rad, pose.body.roll_rad);
}

std::optional<Contact> UgvModel::deepest_contact(const Pose& pose, double t_s,
                                                 double inflate_m) const {
  const Eigen::Vector3d position(pose.x_m, pose.y_m, pose.body.z_m);
  const Eigen::Matrix3d rotation =
      body_rotation(pose.yaw_rad, pose.body.pitch_rad, pose.body.roll_rad);
  std::optional<Contact> deepest;
  for (const Eigen::Vector4d& sphere : spheres_) {
    const Eigen::Vector3d centre = position + rotation * sphere.head<3>();
    auto contact = terrain_.sphere_contact(centre, sphere.w() + inflate_m, t_s);
    if (contact && (!deepest || contact->penetration_m > deepest->penetration_m)) {
      deepest = std::move(contact);
    }
  }
  return deepest;
}

std::optional<UgvCollision> UgvModel::step(double dt_s) {
  const double t1 = state_.t_s + dt_s;
  state_.stopped_by_command =
      !command_ || command_->hold || t1 - command_->stamp_s > params_.command_timeout_s;
  const double target_speed =
      state_.stopped_by_command ? 0.0
                                : std::clamp(command_->forward_mps, -params_.max_reverse_speed_mps,
                                             params_.max_speed_mps);
  const double target_yaw_rate =
      state_.stopped_by_command ? 0.0 : clamp_abs(command_->yaw_rate_rps, params_.max_yaw_rate_rps);

  // Drive: the brake limit applies while the speed's magnitude shrinks.
  double speed = state_.wheel_speed_mps;
  const double speed_change = target_speed - speed;
  const double accel_limit =
      speed * speed_change < 0.0 ? params_.max_brake_mps2 : params_.max_accel_mps2;
  speed += clamp_abs(speed_change, accel_limit * dt_s);

  // Steering: the exact step of a first-order lag, then the rate limit.
  double yaw_rate = state_.yaw_rate_rps;
  const double lag_step =
      (target_yaw_rate - yaw_rate) * (1.0 - std::exp(-dt_s / params_.steering_time_constant_s));
  yaw_rate += clamp_abs(lag_step, params_.steering_rate_limit_rps2 * dt_s);

  // Slip on the floor under the wheels at the start of the step: speed lost, and
  // a sideways drift (Gauss-Markov, so its statistics do not depend on dt).
  const double slip = state_.body.wheel_slip;
  const double decay = std::exp(-dt_s / params_.lateral_slip_time_constant_s);
  const double drift_sigma = params_.lateral_slip_ratio * slip * std::abs(speed);
  std::normal_distribution<double> unit(0.0, 1.0);
  double lateral = state_.lateral_slip_mps * decay;
  if (drift_sigma > 0.0) lateral += drift_sigma * std::sqrt(1.0 - decay * decay) * unit(rng_);
  const double ground_speed = speed * (1.0 - slip);

  const double mid_yaw = state_.yaw_rad + 0.5 * yaw_rate * dt_s;
  const double x1 =
      state_.x_m + (ground_speed * std::cos(mid_yaw) - lateral * std::sin(mid_yaw)) * dt_s;
  const double y1 =
      state_.y_m + (ground_speed * std::sin(mid_yaw) + lateral * std::cos(mid_yaw)) * dt_s;
  const double yaw1 = std::remainder(state_.yaw_rad + yaw_rate * dt_s, 2.0 * M_PI);
  const Pose here{state_.x_m, state_.y_m, state_.yaw_rad, state_.body};
  Pose next{x1, y1, yaw1, fit_body_plane(terrain_, footprint_, x1, y1, yaw1, state_.body)};

  // A move deeper into something is refused; moving out of a contact (or a
  // person walking into the stopped vehicle) is not.
  const std::optional<Contact> hit = deepest_contact(next, t1, 0.0);
  if (hit) {
    const std::optional<Contact> before = deepest_contact(here, t1, 0.0);
    if (!before || hit->penetration_m > before->penetration_m + 1e-9) {
      next = here;
      speed = 0.0;
      yaw_rate = 0.0;
      lateral = 0.0;
    }
  }
  state_.t_s = t1;
  state_.wheel_speed_mps = speed;
  state_.yaw_rate_rps = yaw_rate;
  state_.lateral_slip_mps = lateral;
  set_pose(next);
  motion_.push(state_.position, state_.rotation, dt_s);

  if (hit) {
    if (in_contact_) return std::nullopt;
    in_contact_ = true;
    return UgvCollision{t1, hit->what, hit->point, hit->penetration_m};
  }
  // A contact ends once the body is clear by more than one step's travel, so a
  // vehicle pushing against a wall reports it once, not every other step.
  if (in_contact_) {
    const double margin = 0.02 + params_.max_speed_mps * dt_s;
    if (!deepest_contact(next, t1, margin)) in_contact_ = false;
  }
  return std::nullopt;
}

}  // namespace flisp::sim
