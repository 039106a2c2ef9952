#include "components/sim_uav/uav_model.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flisp::sim {
namespace {

constexpr double kGravity = 9.81;
// Below this speed a braking UAV counts as stopped and latches its hold position.
constexpr double kStoppedSpeedMps = 0.05;
// Correlation time of the gusts.
constexpr double kGustTimeS = 1.0;

double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// Scales the horizontal part of v down to at most `limit`.
void limit_horizontal(Eigen::Vector3d& v, double limit) {
  const double h = std::hypot(v.x(), v.y());
  if (h > limit) {
    v.x() *= limit / h;
    v.y() *= limit / h;
  }
}

}  // namespace

UavModel::UavModel(const UavModelParams& params, const Eigen::Vector3d& position, double yaw_rad,
                   ContactFn contact)
    : params_(params), contact_(std::move(contact)), hold_position_(position), rng_(params.seed) {
  state_.position = position;
  state_.yaw_rad = wrap_angle(yaw_rad);
}

void UavModel::command(const UavSetpoint& setpoint, double t_s) {
  setpoint_ = setpoint;
  setpoint_time_s_ = t_s;
  // A new velocity command ends any position hold; a hold command keeps (or
  // re-latches once stopped) the current one.
  if (!setpoint.hold) hold_position_.reset();
}

std::optional<Contact> UavModel::step(double dt_s, double t_s) {
  std::optional<Contact> first;
  if (dt_s <= 0.0) return first;
  const int pieces = static_cast<int>(std::ceil(dt_s / params_.max_substep_s - 1e-9));
  const double piece = dt_s / pieces;
  for (int i = 0; i < pieces; ++i) {
    auto contact = substep(piece, t_s - (pieces - 1 - i) * piece);
    if (contact && !first) first = std::move(contact);
  }
  return first;
}

std::optional<Contact> UavModel::substep(double dt_s, double t_s) {
  if (!state_.crashed) {
    const Eigen::Vector3d v_des = desired_velocity(t_s);
    // Exact first-order response over the substep, then the acceleration limits.
    const double alpha = 1.0 - std::exp(-dt_s / params_.tau_s);
    const Eigen::Vector3d a = limit_acceleration((v_des - state_.velocity) * alpha / dt_s);
    if (params_.disturbance_mps2 > 0.0) {
      // Ornstein-Uhlenbeck gust: stationary std. dev. disturbance_mps2.
      const double kick = params_.disturbance_mps2 * std::sqrt(2.0 * dt_s / kGustTimeS);
      for (int k = 0; k < 3; ++k) gust_[k] += -gust_[k] * dt_s / kGustTimeS + kick * normal_(rng_);
    }
    const Eigen::Vector3d v_new = state_.velocity + (a + gust_) * dt_s;
    state_.position += 0.5 * (state_.velocity + v_new) * dt_s;
    state_.acceleration = (v_new - state_.velocity) / dt_s;
    state_.velocity = v_new;

    const double rate_des =
        hovering_ ? 0.0
                  : std::clamp(setpoint_.yaw_rate_radps, -params_.limits.yaw_rate_radps,
                               params_.limits.yaw_rate_radps);
    const double rate_new = state_.yaw_rate_radps + (rate_des - state_.yaw_rate_radps) * alpha;
    state_.yaw_rad = wrap_angle(state_.yaw_rad + 0.5 * (state_.yaw_rate_radps + rate_new) * dt_s);
    state_.yaw_rate_radps = rate_new;
  }

  std::optional<Contact> contact = contact_(state_.position, params_.radius_m, t_s);
  const bool begins = contact.has_value() && !in_contact_;
  in_contact_ = contact.has_value();
  if (contact && !state_.crashed) {
    state_.crashed = true;
    state_.velocity.setZero();
    state_.acceleration.setZero();
    state_.yaw_rate_radps = 0.0;
  }
  if (!begins) contact.reset();
  return contact;
}

Eigen::Vector3d UavModel::desired_velocity(double t_s) {
  hovering_ = !setpoint_time_s_ || setpoint_.hold ||
              t_s - *setpoint_time_s_ > params_.hover_timeout_s;
  if (!hovering_) {
    hold_position_.reset();
    Eigen::Vector3d v = setpoint_.linear;
    if (setpoint_.frame == UavSetpoint::Frame::kBody) {
      v = Eigen::AngleAxisd(state_.yaw_rad, Eigen::Vector3d::UnitZ()) * v;
    }
    return limit_velocity(v);
  }
  // Brake to a stop, then hold where it stopped (against gusts and drift).
  if (!hold_position_ && state_.velocity.norm() < kStoppedSpeedMps) {
    hold_position_ = state_.position;
  }
  if (!hold_position_) return Eigen::Vector3d::Zero();
  return limit_velocity(params_.hold_gain_per_s * (*hold_position_ - state_.position));
}

Eigen::Vector3d UavModel::limit_velocity(Eigen::Vector3d v) const {
  limit_horizontal(v, params_.limits.horizontal_speed_mps);
  v.z() = std::clamp(v.z(), -params_.limits.down_speed_mps, params_.limits.up_speed_mps);
  return v;
}

Eigen::Vector3d UavModel::limit_acceleration(Eigen::Vector3d a) const {
  limit_horizontal(a, params_.limits.horizontal_accel_mps2);
  a.z() = std::clamp(a.z(), -params_.limits.vertical_accel_mps2,
                     params_.limits.vertical_accel_mps2);
  return a;
}

Eigen::Quaterniond UavModel::orientation() const {
  const Eigen::Vector3d heading(std::cos(state_.yaw_rad), std::sin(state_.yaw_rad), 0.0);
  Eigen::Vector3d thrust = state_.acceleration + Eigen::Vector3d(0.0, 0.0, kGravity);
  if (thrust.z() < 0.1 * kGravity) thrust.z() = 0.1 * kGravity;  // never upside down
  const Eigen::Vector3d z = thrust.normalized();
  const Eigen::Vector3d y = z.cross(heading).normalized();
  Eigen::Matrix3d r;
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return Eigen::Quaterniond(r).normalized();
}

}  // namespace flisp::sim
