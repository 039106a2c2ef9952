// The IMU model: gravity and motion in the mount frame, noise, bias, vibration.
#include "components/sim_ugv/imu_model.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "components/sim_ugv/body_plane.h"
#include "components/sim_ugv/simulated_ugv.h"
#include "tests/sim_ugv/fake_terrain.h"

namespace flisp::sim::test {
namespace {

constexpr double kDt = 0.01;

ImuErrors no_errors() {
  ImuErrors e;
  e.accel_noise_mps2 = 0.0;
  e.gyro_noise_rps = 0.0;
  e.accel_bias_mps2 = 0.0;
  e.gyro_bias_rps = 0.0;
  e.accel_bias_walk_mps2_per_sqrt_s = 0.0;
  e.gyro_bias_walk_rps_per_sqrt_s = 0.0;
  e.vibration_accel_mps2_per_mps = 0.0;
  e.vibration_gyro_rps_per_mps = 0.0;
  return e;
}

// `n` readings of an IMU at rest at the given base_link attitude.
std::vector<ImuSample> at_rest(ImuModel& imu, const Eigen::Matrix3d& attitude, int n) {
  const Eigen::Vector3d position(1.0, 2.0, 0.5);
  imu.reset(0.0, position, attitude);
  std::vector<ImuSample> samples;
  for (int i = 1; i <= n; ++i)
    samples.push_back(imu.measure(i * kDt, kDt, position, attitude, 0.0));
  return samples;
}

struct Stats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
};

template <class Get>
Stats stats(const std::vector<ImuSample>& samples, Get get) {
  Stats s;
  for (const ImuSample& x : samples) s.mean += get(x);
  s.mean /= static_cast<double>(samples.size());
  for (const ImuSample& x : samples) s.sigma += (get(x) - s.mean).cwiseAbs2();
  s.sigma = (s.sigma / static_cast<double>(samples.size() - 1)).cwiseSqrt();
  return s;
}

TEST_CASE("at rest the IMU measures +g along the floor's up, in the mount frame", "[sim_ugv]") {
  SECTION("level, mounted level: (0, 0, +9.81)") {
    ImuModel imu(ImuMount{}, no_errors(), 1);
    const ImuSample s = at_rest(imu, Eigen::Matrix3d::Identity(), 3).back();
    CHECK(s.specific_force.isApprox(Eigen::Vector3d(0, 0, 9.81), 1e-12));
    CHECK(s.angular_rate.norm() < 1e-12);
  }
  SECTION("mounted rolled by 90 deg: up is the IMU's +y") {
    ImuMount mount;
    mount.rotation = body_rotation(0.0, 0.0, M_PI / 2);
    ImuModel imu(mount, no_errors(), 1);
    const ImuSample s = at_rest(imu, Eigen::Matrix3d::Identity(), 3).back();
    CHECK(s.specific_force.isApprox(Eigen::Vector3d(0, 9.81, 0), 1e-12));
  }
  SECTION("any mount on a tilted vehicle: (R_body R_mount)^T (0, 0, g)") {
    ImuMount mount;
    mount.rotation = body_rotation(0.3, -0.2, 0.1);
    const Eigen::Matrix3d attitude = body_rotation(1.0, 0.05, -0.1);
    ImuModel imu(mount, no_errors(), 1);
    const ImuSample s = at_rest(imu, attitude, 3).back();
    const Eigen::Vector3d expected =
        (attitude * mount.rotation).transpose() * Eigen::Vector3d(0, 0, 9.81);
    CHECK(s.specific_force.isApprox(expected, 1e-12));
  }
}

TEST_CASE("white noise has the configured sigma around the true value", "[sim_ugv]") {
  ImuErrors e = no_errors();
  e.accel_noise_mps2 = 0.05;
  e.gyro_noise_rps = 0.003;
  ImuModel imu(ImuMount{}, e, 42);
  const auto samples = at_rest(imu, Eigen::Matrix3d::Identity(), 20000);
  const Stats f = stats(samples, [](const ImuSample& s) { return s.specific_force; });
  const Stats w = stats(samples, [](const ImuSample& s) { return s.angular_rate; });
  const double n = std::sqrt(20000.0);
  for (int axis = 0; axis < 3; ++axis) {
    CHECK(f.mean(axis) == Approx(axis == 2 ? 9.81 : 0.0).margin(4 * 0.05 / n));
    CHECK(f.sigma(axis) == Approx(0.05).epsilon(0.03));
    CHECK(w.mean(axis) == Approx(0.0).margin(4 * 0.003 / n));
    CHECK(w.sigma(axis) == Approx(0.003).epsilon(0.03));
  }
}

TEST_CASE("biases: turn-on sigma, then a random walk growing as sqrt(t)", "[sim_ugv]") {
  ImuErrors e = no_errors();
  e.gyro_bias_rps = 0.002;
  e.accel_bias_walk_mps2_per_sqrt_s = 0.001;
  std::vector<double> turn_on;
  std::vector<double> walked;
  const int seconds = 100;
  for (uint64_t seed = 0; seed < 100; ++seed) {
    ImuModel imu(ImuMount{}, e, seed);
    for (int axis = 0; axis < 3; ++axis) turn_on.push_back(imu.gyro_bias()(axis));
    const auto samples = at_rest(imu, Eigen::Matrix3d::Identity(), seconds * 100);
    // The reading carries the bias: with no noise it is the bias exactly.
    CHECK((samples.back().specific_force - Eigen::Vector3d(0, 0, 9.81) - imu.accel_bias()).norm() <
          1e-12);
    for (int axis = 0; axis < 3; ++axis) walked.push_back(imu.accel_bias()(axis));
  }
  auto rms = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x * x;
    return std::sqrt(sum / static_cast<double>(v.size()));
  };
  CHECK(rms(turn_on) == Approx(0.002).epsilon(0.15));
  CHECK(rms(walked) == Approx(0.001 * std::sqrt(seconds)).epsilon(0.15));
}

// Steady straight drive on a flat floor at `speed`: the specific force's
// deviation from its true value.
Stats vibration_at(double speed) {
  FakeTerrain floor;
  ImuErrors e = no_errors();
  e.vibration_accel_mps2_per_mps = 0.4;
  e.vibration_gyro_rps_per_mps = 0.02;
  UgvModelParams p;
  SimulatedUgv ugv(p, ImuMount{}, e, WheelOdometryErrors{}, floor, 0.0, 0.0, 0.0, 0.0);
  std::vector<ImuSample> deviations;
  for (int i = 0; i < 2000; ++i) {
    ugv.command({speed, 0.0, false, ugv.vehicle().state().t_s});
    const SimulatedUgv::Step step = ugv.step(kDt);
    if (i < 1000) continue;  // up to speed
    ImuSample d;
    d.specific_force = step.imu.specific_force - ugv.imu().truth().specific_force;
    d.angular_rate = step.imu.angular_rate - ugv.imu().truth().angular_rate;
    deviations.push_back(d);
  }
  return stats(deviations, [](const ImuSample& s) { return s.specific_force; });
}

TEST_CASE("vibration grows linearly with speed and vanishes at rest", "[sim_ugv]") {
  const Stats rest = vibration_at(0.0);
  const Stats slow = vibration_at(0.5);
  const Stats fast = vibration_at(1.5);
  CHECK(rest.sigma.norm() == 0.0);
  for (int axis = 0; axis < 3; ++axis) {
    // A sinusoid of amplitude k v has sigma k v / sqrt(2).
    CHECK(slow.sigma(axis) == Approx(0.4 * 0.5 / std::sqrt(2.0)).epsilon(0.05));
    CHECK(fast.sigma(axis) == Approx(0.4 * 1.5 / std::sqrt(2.0)).epsilon(0.05));
    CHECK(std::abs(fast.mean(axis)) < 0.02);
  }
}

TEST_CASE("turning: centripetal force v w, and the lever arm's w^2 r", "[sim_ugv]") {
  FakeTerrain floor;
  UgvModelParams p;
  SECTION("IMU at base_link: f_y = v w, w_z = w") {
    ImuMount mount;
    mount.position_m.setZero();
    SimulatedUgv ugv(p, mount, no_errors(), WheelOdometryErrors{}, floor, 0.0, 0.0, 0.0, 0.0);
    SimulatedUgv::Step step;
    for (int i = 0; i < 2000; ++i) {
      ugv.command({1.0, 0.4, false, ugv.vehicle().state().t_s});
      step = ugv.step(kDt);
    }
    const double w = ugv.vehicle().state().yaw_rate_rps;
    REQUIRE(w == Approx(0.4).epsilon(1e-4));
    CHECK(step.imu.specific_force.y() == Approx(1.0 * w).epsilon(1e-3));
    CHECK(step.imu.specific_force.x() == Approx(0.0).margin(1e-3));
    CHECK(step.imu.specific_force.z() == Approx(9.81).epsilon(1e-9));
    CHECK(step.imu.angular_rate.z() == Approx(w).epsilon(1e-9));
  }
  SECTION("IMU 0.3 m ahead, turning on the spot: f_x = -w^2 r") {
    ImuMount mount;
    mount.position_m = Eigen::Vector3d(0.3, 0.0, 1.1);
    SimulatedUgv ugv(p, mount, no_errors(), WheelOdometryErrors{}, floor, 0.0, 0.0, 0.0, 0.0);
    SimulatedUgv::Step step;
    for (int i = 0; i < 2000; ++i) {
      ugv.command({0.0, 0.5, false, ugv.vehicle().state().t_s});
      step = ugv.step(kDt);
    }
    CHECK(step.imu.specific_force.x() == Approx(-0.25 * 0.3).epsilon(1e-3));
    CHECK(step.imu.specific_force.y() == Approx(0.0).margin(1e-6));
  }
  SECTION("accelerating straight: f_x = a") {
    SimulatedUgv ugv(p, ImuMount{}, no_errors(), WheelOdometryErrors{}, floor, 0.0, 0.0, 0.0, 0.0);
    SimulatedUgv::Step step;
    for (int i = 0; i < 100; ++i) {
      ugv.command({1.5, 0.0, false, ugv.vehicle().state().t_s});
      step = ugv.step(kDt);
    }
    CHECK(step.imu.specific_force.x() == Approx(p.max_accel_mps2).epsilon(1e-6));
  }
}

TEST_CASE("the same seed gives the same IMU samples", "[sim_ugv]") {
  ImuErrors e;  // the defaults: every error on
  ImuModel a(ImuMount{}, e, 5);
  ImuModel b(ImuMount{}, e, 5);
  ImuModel c(ImuMount{}, e, 6);
  const auto sa = at_rest(a, Eigen::Matrix3d::Identity(), 100);
  const auto sb = at_rest(b, Eigen::Matrix3d::Identity(), 100);
  const auto sc = at_rest(c, Eigen::Matrix3d::Identity(), 100);
  for (std::size_t i = 0; i < sa.size(); ++i) {
    CHECK(sa[i].specific_force == sb[i].specific_force);
    CHECK(sa[i].angular_rate == sb[i].angular_rate);
  }
  CHECK(sa.back().specific_force != sc.back().specific_force);
}

}  // namespace
}  // namespace flisp::sim::test
