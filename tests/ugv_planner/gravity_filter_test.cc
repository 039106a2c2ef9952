// The gravity direction for roll and pitch: the complementary filter that carries
// the up direction with the gyro and pulls it towards the accelerometer.
#include "components/ugv_planner/gravity_filter.h"

#include <cmath>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "components/ugv_planner/attitude_estimation.h"

namespace flisp::ugv {
namespace {

constexpr double kG = 9.81;
constexpr double kRateHz = 100.0;

double pitch_of(const Eigen::Vector3d& f) { return roll_pitch_from_specific_force(f).pitch_rad; }

TEST_CASE("at rest the filter gives the accelerometer's direction", "[gravity_filter]") {
  GravityFilter filter{GravityFilterParams{}};
  CHECK(filter.specific_force().isZero());
  const Eigen::Vector3d tilted = kG * Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  for (int i = 0; i < 500; ++i) filter.update(i / kRateHz, tilted, Eigen::Vector3d::Zero());
  CHECK(filter.specific_force().isApprox(tilted, 1e-9));
}

TEST_CASE("braking tilts the specific force, barely the filtered gravity", "[gravity_filter]") {
  // Level and at rest, then 1 s of braking at 1.5 m/s^2: the accelerometer reads
  // (-1.5, 0, 9.81), a pitch of 0.152 rad; the vehicle does not turn (gyro 0).
  GravityFilterParams params;  // time constant 5 s
  GravityFilter filter(params);
  double t = 0.0;
  for (int i = 0; i < 300; ++i, t += 1.0 / kRateHz) {
    filter.update(t, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d::Zero());
  }
  const Eigen::Vector3d braking(-1.5, 0.0, kG);
  for (int i = 0; i < 100; ++i, t += 1.0 / kRateHz) {
    filter.update(t, braking, Eigen::Vector3d::Zero());
  }
  const double raw = pitch_of(braking);
  const double filtered = pitch_of(filter.specific_force());
  CHECK(raw == Approx(0.1517).margin(1e-3));
  // 1 - exp(-1 / 5) of the raw tilt, and no more.
  CHECK(std::abs(filtered) < 0.2 * std::abs(raw));
  CHECK(std::abs(filtered) > 0.1 * std::abs(raw));
  // Without the filter (time constant 0) each sample passes through.
  GravityFilterParams off;
  off.time_constant_s = 0.0;
  GravityFilter raw_filter(off);
  raw_filter.update(0.0, braking, Eigen::Vector3d::Zero());
  CHECK(raw_filter.specific_force().isApprox(braking, 1e-12));
}

TEST_CASE("a real rotation is followed at once, through the gyro", "[gravity_filter]") {
  // The vehicle pitches nose-up by 0.2 rad in 1 s (onto a ramp): in its frame,
  // gravity turns by -0.2 rad about y; the gyro reads +0.2 rad/s about y.
  GravityFilter filter{GravityFilterParams{}};
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += 1.0 / kRateHz) {
    filter.update(t, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d::Zero());
  }
  double pitch = 0.0;
  for (int i = 0; i < 100; ++i, t += 1.0 / kRateHz) {
    pitch += 0.2 / kRateHz;
    const Eigen::Vector3d f =
        Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0.0, 0.0, kG);
    filter.update(t, f, Eigen::Vector3d(0.0, 0.2, 0.0));
  }
  CHECK(pitch_of(filter.specific_force()) == Approx(0.2).margin(0.003));
}

TEST_CASE("the gyro's bias is learnt", "[gravity_filter]") {
  // At rest with a gyro reading 0.01 rad/s about x: without the integral term the
  // estimate would settle 0.01 * 5 = 0.05 rad off.
  GravityFilterParams params;
  params.bias_time_constant_s = 5.0;
  GravityFilter filter(params);
  double t = 0.0;
  for (int i = 0; i < 6000; ++i, t += 1.0 / kRateHz) {
    filter.update(t, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d(0.01, 0.0, 0.0));
  }
  CHECK(filter.gyro_bias().x() == Approx(0.01).margin(1e-3));
  CHECK(roll_pitch_from_specific_force(filter.specific_force()).roll_rad ==
        Approx(0.0).margin(2e-3));
}

TEST_CASE("a gap or a step back in time restarts from the sample", "[gravity_filter]") {
  GravityFilter filter{GravityFilterParams{}};
  filter.update(0.0, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d::Zero());
  const Eigen::Vector3d tilted(2.0, 0.0, kG);
  filter.update(1.0, tilted, Eigen::Vector3d::Zero());  // 1 s > max_gap_s
  CHECK(filter.specific_force().isApprox(tilted, 1e-12));
  filter.update(0.5, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d::Zero());  // back in time
  CHECK(filter.specific_force().isApprox(Eigen::Vector3d(0.0, 0.0, kG), 1e-12));
  // Non-finite samples are ignored.
  filter.update(0.51, Eigen::Vector3d(NAN, 0.0, kG), Eigen::Vector3d::Zero());
  CHECK(filter.specific_force().allFinite());
  CHECK(GravityFilterParams{}.validate().empty());
  GravityFilterParams bad;
  bad.time_constant_s = -1.0;
  CHECK(bad.validate() == "imu_filter.time_constant_s = -1 is outside [0, 1000] s");
}

}  // namespace
}  // namespace flisp::ugv
