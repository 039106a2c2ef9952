#include "components/gimbal_tracker/uav_kalman_filter.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace flisp::tracker {
namespace {

// Two unit vectors perpendicular to `d` and to each other (rows).
Eigen::Matrix<double, 2, 3> perpendicular_basis(const Eigen::Vector3d& d) {
  const Eigen::Vector3d helper =
      std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d a = d.cross(helper).normalized();
  const Eigen::Vector3d b = d.cross(a);
  Eigen::Matrix<double, 2, 3> basis;
  basis.row(0) = a.transpose();
  basis.row(1) = b.transpose();
  return basis;
}

}  // namespace

void UavKalmanFilter::initialise(const Eigen::Vector3d& position, const Eigen::Matrix3d& covariance) {
  x_.head<3>() = position;
  x_.tail<3>().setZero();
  P_.setZero();
  P_.topLeftCorner<3, 3>() = covariance;
  P_.bottomRightCorner<3, 3>() =
      Eigen::Matrix3d::Identity() * params_.initial_speed_sigma * params_.initial_speed_sigma;
  initialised_ = true;
}

void UavKalmanFilter::predict(double dt_s, double ugv_yaw_rate) {
  if (!initialised_ || dt_s <= 0.0) return;
  Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Identity();
  F.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity() * dt_s;
  // The body frame turns by yaw_rate * dt: fixed vectors turn the other way in it.
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(-ugv_yaw_rate * dt_s, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  T.topLeftCorner<3, 3>() = turn;
  T.bottomRightCorner<3, 3>() = turn;
  const Eigen::Matrix<double, 6, 6> A = T * F;
  const double q = params_.accel_noise;
  Eigen::Matrix<double, 6, 6> Q;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  Q << I * q * dt_s * dt_s * dt_s / 3.0, I * q * dt_s * dt_s / 2.0,
       I * q * dt_s * dt_s / 2.0, I * q * dt_s;
  x_ = A * x_;
  P_ = A * P_ * A.transpose() + Q;
}

template <int M>
bool UavKalmanFilter::update(const Eigen::Matrix<double, M, 1>& residual,
                             const Eigen::Matrix<double, M, 6>& H,
                             const Eigen::Matrix<double, M, M>& R, double gate) {
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::Matrix<double, M, M> S_inv = S.inverse();
  if (!S_inv.allFinite()) return false;
  if (residual.dot(S_inv * residual) > gate) return false;
  const Eigen::Matrix<double, 6, M> K = P_ * H.transpose() * S_inv;
  x_ += K * residual;
  // Joseph form: stays symmetric and positive with a large gain.
  const Eigen::Matrix<double, 6, 6> IKH = Eigen::Matrix<double, 6, 6>::Identity() - K * H;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  return true;
}

bool UavKalmanFilter::update_bearing(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                     double sigma_rad) {
  if (!initialised_) return false;
  // Linearised at the prediction: the components across the measured ray of
  // (UAV - origin) should be zero; their noise grows with the range.
  const Eigen::Vector3d d = direction.normalized();
  const Eigen::Matrix<double, 2, 3> B = perpendicular_basis(d);
  const Eigen::Vector3d offset = x_.head<3>() - origin;
  const double range = std::max(offset.dot(d), 0.1);
  Eigen::Matrix<double, 2, 6> H = Eigen::Matrix<double, 2, 6>::Zero();
  H.leftCols<3>() = B;
  const Eigen::Vector2d residual = -B * offset;
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * std::pow(range * sigma_rad, 2);
  return update<2>(residual, H, R, params_.gate_bearing);
}

bool UavKalmanFilter::update_position(const Eigen::Vector3d& position,
                                      const Eigen::Matrix3d& covariance) {
  if (!initialised_) return false;
  Eigen::Matrix<double, 3, 6> H = Eigen::Matrix<double, 3, 6>::Zero();
  H.leftCols<3>().setIdentity();
  return update<3>(position - x_.head<3>(), H, covariance, params_.gate_position);
}

Eigen::Matrix3d line_of_sight_covariance(const Eigen::Vector3d& direction, double range_m,
                                         double sigma_rad, double sigma_range_m) {
  const Eigen::Vector3d d = direction.normalized();
  const Eigen::Matrix<double, 2, 3> B = perpendicular_basis(d);
  const double across = std::pow(range_m * sigma_rad, 2);
  return B.transpose() * B * across + d * d.transpose() * sigma_range_m * sigma_range_m;
}

}  // namespace flisp::tracker
