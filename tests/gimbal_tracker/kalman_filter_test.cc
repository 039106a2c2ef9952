// The UAV's Kalman filter: it converges on a moving UAV from noisy LiDAR-like
// positions, a bearing narrows it only across the line of sight, outliers are
// gated out, and the UGV's own turning is taken out of the prediction.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "components/gimbal_tracker/uav_kalman_filter.h"
#include "components/gimbal_tracker/yaw_filter.h"

namespace flisp::tracker {
namespace {

TEST_CASE("the filter follows a UAV at constant velocity from noisy positions", "[gimbal_tracker]") {
  KalmanParams params;
  params.accel_noise = 0.01;  // a steady UAV: the filter averages the noise out
  UavKalmanFilter f{params};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  const Eigen::Vector3d v(0.5, -0.3, 0.1);
  f.initialise({10.0, 0.0, 1.5}, Eigen::Matrix3d::Identity() * 0.01);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.05 * 0.05;
  for (int k = 1; k <= 100; ++k) {
    f.predict(0.1, 0.0);
    const Eigen::Vector3d truth = Eigen::Vector3d(10.0, 0.0, 1.5) + v * (0.1 * k);
    REQUIRE(f.update_position(truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), R));
  }
  const Eigen::Vector3d truth = Eigen::Vector3d(10.0, 0.0, 1.5) + v * 10.0;
  CHECK((f.position() - truth).norm() < 0.05);
  CHECK((f.velocity() - v).norm() < 0.1);
  CHECK(std::sqrt(f.position_covariance().trace()) < 0.08);
}

TEST_CASE("a bearing narrows the estimate across the line of sight only", "[gimbal_tracker]") {
  UavKalmanFilter f{KalmanParams{}};
  f.initialise({10.0, 0.5, 0.0}, Eigen::Matrix3d::Identity() * 1.0);
  // The UAV is truly straight ahead along x from the origin.
  REQUIRE(f.update_bearing(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.001));
  CHECK(std::abs(f.position().y()) < 0.02);
  CHECK(f.position().x() == Approx(10.0).margin(0.01));
  const Eigen::Matrix3d P = f.position_covariance();
  CHECK(P(0, 0) == Approx(1.0).margin(1e-3));  // range: unchanged
  CHECK(P(1, 1) < 1e-3);
  CHECK(P(2, 2) < 1e-3);
}

TEST_CASE("measurements outside the chi-square gate are rejected", "[gimbal_tracker]") {
  UavKalmanFilter f{KalmanParams{}};
  f.initialise({10.0, 0.0, 2.0}, Eigen::Matrix3d::Identity() * 0.01);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() * 0.0025;
  CHECK_FALSE(f.update_position({12.0, 0.0, 2.0}, R));  // 2 m off at 0.1 m std. dev.
  CHECK(f.position().x() == Approx(10.0));
  CHECK_FALSE(f.update_bearing(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.3, 0.2).normalized(),
                               0.002));
  CHECK(f.update_position({10.1, 0.0, 2.0}, R));
}

TEST_CASE("prediction takes the UGV's yaw out: a still UAV turns the other way", "[gimbal_tracker]") {
  UavKalmanFilter f{KalmanParams{}};
  f.initialise({10.0, 0.0, 2.0}, Eigen::Matrix3d::Identity() * 0.01);
  for (int k = 0; k < 100; ++k) f.predict(0.01, 0.5);  // the UGV turns left by 0.5 rad
  CHECK(f.position().x() == Approx(10.0 * std::cos(0.5)).margin(1e-6));
  CHECK(f.position().y() == Approx(-10.0 * std::sin(0.5)).margin(1e-6));
  CHECK(f.position().z() == Approx(2.0));
}

TEST_CASE("line-of-sight covariance is long along the ray", "[gimbal_tracker]") {
  const Eigen::Matrix3d c = line_of_sight_covariance(Eigen::Vector3d::UnitX(), 10.0, 0.001, 0.5);
  CHECK(c(0, 0) == Approx(0.25));
  CHECK(c(1, 1) == Approx(1e-4));
  CHECK(c(2, 2) == Approx(1e-4));
  CHECK(std::abs(c(0, 1)) < 1e-12);
}

TEST_CASE("yaw is measured, held with growing variance, and wraps", "[gimbal_tracker]") {
  YawFilter y{YawFilterParams{}};
  CHECK_FALSE(y.known());
  REQUIRE(y.update(3.1, 0.1));
  REQUIRE(y.update(-3.1, 0.1));  // 0.08 rad away across the wrap
  CHECK(std::abs(std::remainder(y.yaw() - M_PI, 2 * M_PI)) < 0.01);
  const double v = y.variance();
  y.predict(2.0, 0.0);
  CHECK(y.variance() == Approx(v + 0.1));
  CHECK_FALSE(y.update(1.5, 0.05));  // far outside the gate
  y.predict(1.0, -0.2);  // the UGV turns left: the UAV's yaw seen from it goes down
  CHECK(std::abs(std::remainder(y.yaw() - (M_PI - 0.2), 2 * M_PI)) < 0.01);
  y.predict(2.0, 0.5 - 0.2);  // the UAV turns faster than the UGV: its yaw goes up
  CHECK(std::abs(std::remainder(y.yaw() - (M_PI + 0.4), 2 * M_PI)) < 0.01);
}

}  // namespace
}  // namespace flisp::tracker
