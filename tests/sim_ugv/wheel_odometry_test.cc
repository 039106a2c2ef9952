// Wheel odometry: exact with no errors, drifting with them, its covariance
// growing with distance.
#include <catch2/catch.hpp>
#include <cmath>

#include "components/sim_ugv/simulated_ugv.h"
#include "tests/sim_ugv/fake_terrain.h"

namespace flisp::sim::test {
namespace {

constexpr double kDt = 0.01;

ImuErrors no_imu_errors() {
  ImuErrors e;
  e.accel_noise_mps2 = e.gyro_noise_rps = 0.0;
  e.accel_bias_mps2 = e.gyro_bias_rps = 0.0;
  e.accel_bias_walk_mps2_per_sqrt_s = e.gyro_bias_walk_rps_per_sqrt_s = 0.0;
  e.vibration_accel_mps2_per_mps = e.vibration_gyro_rps_per_mps = 0.0;
  return e;
}

// The odometry's position error (it starts at the true start pose, here the
// origin facing +x) after each of `legs` of `seconds`, on a winding drive.
std::vector<double> errors_along(const ImuErrors& imu, const WheelOdometryErrors& odometry,
                                 int legs, double seconds) {
  FakeTerrain floor;
  SimulatedUgv ugv(UgvModelParams{}, ImuMount{}, imu, odometry, floor, 0.0, 0.0, 0.0, 0.0);
  std::vector<double> errors;
  int step = 0;
  for (int leg = 0; leg < legs; ++leg) {
    for (int i = 0; i < static_cast<int>(seconds / kDt); ++i, ++step) {
      const double yaw_rate = 0.3 * std::sin(0.2 * step * kDt);
      ugv.command({1.0, yaw_rate, false, ugv.vehicle().state().t_s});
      ugv.step(kDt);
    }
    const UgvState& truth = ugv.vehicle().state();
    errors.push_back(
        std::hypot(ugv.odometry().x_m() - truth.x_m, ugv.odometry().y_m() - truth.y_m));
  }
  return errors;
}

TEST_CASE("with no errors the odometry follows the true pose", "[sim_ugv]") {
  WheelOdometryErrors exact;
  exact.encoder_scale_error = 0.0;
  const auto errors = errors_along(no_imu_errors(), exact, 4, 10.0);
  for (double e : errors) CHECK(e < 1e-6);
}

TEST_CASE("encoder scale error and gyro bias make the odometry drift more and more", "[sim_ugv]") {
  ImuErrors imu = no_imu_errors();
  imu.gyro_bias_rps = 0.002;
  WheelOdometryErrors odometry;
  odometry.encoder_scale_error = 0.02;
  const auto errors = errors_along(imu, odometry, 4, 10.0);
  CHECK(errors[0] > 0.05);
  for (std::size_t i = 1; i < errors.size(); ++i) CHECK(errors[i] > errors[i - 1]);
}

TEST_CASE("the reported covariance grows with the distance driven", "[sim_ugv]") {
  WheelOdometryErrors e;
  e.xy_sigma_per_sqrt_m = 0.05;
  e.yaw_sigma_per_sqrt_m = 0.01;
  e.encoder_scale_error = 0.0;
  WheelOdometry odometry(e);
  for (int i = 0; i < 1000; ++i) odometry.update(1.0, 0.0, kDt);  // 10 m
  CHECK(odometry.distance_m() == Approx(10.0));
  const auto c = odometry.pose_covariance();
  CHECK(c[0] == Approx(0.05 * 0.05 * 10.0));
  CHECK(c[7] == Approx(0.05 * 0.05 * 10.0));
  CHECK(c[35] == Approx(0.01 * 0.01 * 10.0));
  CHECK(c[14] > 1e3);                                              // z: not estimated
  for (int i = 0; i < 1000; ++i) odometry.update(-1.0, 0.0, kDt);  // back: distance still grows
  CHECK(odometry.pose_covariance()[0] == Approx(0.05 * 0.05 * 20.0));
  CHECK(odometry.x_m() == Approx(0.0).margin(1e-9));
}

}  // namespace
}  // namespace flisp::sim::test
