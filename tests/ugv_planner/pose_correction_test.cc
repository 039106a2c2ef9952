// Stage 9: pose correction (eq. 21-24) against the exact stage-1 transform and an
// independent rotation-matrix implementation.
#include "components/ugv_planner/pose_correction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "components/ugv_planner/attitude_estimation.h"

namespace flisp::ugv {
namespace {

// Rotation matrices written out, independent of Eigen's quaternion and AngleAxis code.
Eigen::Matrix3d rot_x(double a) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return m;
}
Eigen::Matrix3d rot_y(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return m;
}
Eigen::Matrix3d rot_z(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}

// q_d of eq. (2) as the pipeline builds it (attitude_estimation.cc).
Eigen::Quaterniond aligned_from_lidar(double roll, double pitch, double yaw) {
  const Eigen::Quaterniond level(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  return fuse_yaw(level, yaw);
}

// The tunnel's axis in the aligned frame, on a floor 1.2 m below the LiDAR: from 1.5 m
// ahead every step_m, y0 to the side, bending by x^2 / (2 radius) when radius > 0.
std::vector<Eigen::Vector3d> floor_path(std::size_t n, double step_m = 3.0, double y0_m = 0.0,
                                        double radius_m = 0.0) {
  std::vector<Eigen::Vector3d> path;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = 1.5 + step_m * static_cast<double>(i);
    const double bend = radius_m > 0.0 ? x * x / (2.0 * radius_m) : 0.0;
    path.emplace_back(x, y0_m + bend, -1.2);
  }
  return path;
}

double heading(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  return std::atan2(to.y() - from.y(), to.x() - from.x());
}

TEST_CASE("eq. (22): n_transition for several yaws", "[pose_correction]") {
  // n / (1 + exp(-|theta|)), rounded down, at least 1.
  CHECK(transition_point_count(17, 0.0) == 8);     // 8.5
  CHECK(transition_point_count(17, 0.105) == 8);   // 8.946
  CHECK(transition_point_count(17, 0.471) == 10);  // 10.47
  CHECK(transition_point_count(100, 0.0) == 50);
  CHECK(transition_point_count(100, 0.105) == 52);  // 52.62
  CHECK(transition_point_count(100, 0.3) == 57);    // 57.44
  CHECK(transition_point_count(100, -0.3) == 57);   // |theta|
  CHECK(transition_point_count(100, 50.0) == 100);  // the min of eq. (22)
  CHECK(transition_point_count(4, 0.2) == 2);       // 2.2
  CHECK(transition_point_count(3, 0.0) == 1);       // 1.5
  CHECK(transition_point_count(2, 0.0) == 1);
  CHECK(transition_point_count(1, 0.0) == 1);  // 0.5, at least 1
  CHECK(transition_point_count(0, 0.3) == 0);
  for (std::size_t n = 1; n < 300; ++n) {
    for (double yaw : {0.0, 0.1, 0.5, 1.5, 10.0}) {
      const std::size_t t = transition_point_count(n, yaw);
      CHECK(t >= 1);
      CHECK(t <= n);
      CHECK(2 * t + 1 >= n);  // the logistic factor is at least 1/2
    }
  }
}

TEST_CASE("eq. (22) uses the adjusted yaw", "[pose_correction]") {
  const auto path = floor_path(28, 1.76);  // 50 m at yaw 0.35 rad (eq. 3)
  const PoseCorrection c = correct_pose(path, 0.0, 0.35, aligned_from_lidar(0.0, 0.0, 0.35));
  REQUIRE(c.valid);
  CHECK(c.yaw_adjusted_rad == Approx(0.105));
  CHECK(c.transition_points == 14);               // 28 / (1 + e^-0.105) = 14.73
  CHECK(transition_point_count(28, 0.35) == 16);  // the original yaw would give 16.4
}

TEST_CASE("eq. (23): the angle ramps linearly to zero", "[pose_correction]") {
  CHECK(transition_angle_rad(0.1, 0, 10) == Approx(0.1));
  CHECK(transition_angle_rad(0.1, 5, 10) == Approx(0.05));
  CHECK(transition_angle_rad(-0.1, 9, 10) == Approx(-0.01));
  CHECK(transition_angle_rad(0.1, 10, 10) == 0.0);
  CHECK(transition_angle_rad(0.1, 12, 10) == 0.0);
}

TEST_CASE("eq. (24)'s q_theta is the attitude with yaw and roll reduced (matrix check)",
          "[pose_correction]") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  for (int k = 0; k < 200; ++k) {
    const double roll = angle(rng), pitch = angle(rng), yaw = angle(rng);
    const double psi = 0.5 * angle(rng), phi = 0.5 * angle(rng);
    const Eigen::Quaterniond q_d = aligned_from_lidar(roll, pitch, yaw);
    // eq. (2) itself, as matrices
    REQUIRE(q_d.toRotationMatrix().isApprox(rot_z(yaw) * rot_y(pitch) * rot_x(roll), 1e-12));
    const Eigen::Matrix3d expected =
        (rot_z(yaw - psi) * rot_y(pitch) * rot_x(roll - phi)).transpose();
    const Eigen::Quaterniond q_theta = corrected_lidar_from_aligned(q_d, psi, phi);
    CHECK(q_theta.norm() == Approx(1.0).margin(1e-12));
    CHECK(q_theta.toRotationMatrix().isApprox(expected, 1e-12));
    // zero residuals: q_0, the exact inverse of q_d
    CHECK(corrected_lidar_from_aligned(q_d, 0.0, 0.0)
              .toRotationMatrix()
              .isApprox(q_d.toRotationMatrix().transpose(), 1e-12));
  }
}

TEST_CASE("zero yaw and roll (or zero shrink): the exact transform", "[pose_correction]") {
  const auto path = floor_path(17, 3.0, 0.8, 150.0);
  const Eigen::Quaterniond q_d = aligned_from_lidar(0.0, 0.07, 0.0);  // pitched only
  const PoseCorrection c = correct_pose(path, 0.0, 0.0, q_d);
  REQUIRE(c.valid);
  REQUIRE(c.path_m.size() == path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    CHECK((c.path_m[i] - q_d.conjugate() * path[i]).norm() < 1e-12);
  }

  const Eigen::Quaterniond tilted = aligned_from_lidar(0.2, 0.07, 0.3);
  PoseCorrectionParams none;
  none.yaw_shrink = 0.0;
  none.roll_shrink = 0.0;
  const PoseCorrection d = correct_pose(path, 0.2, 0.3, tilted, none);
  REQUIRE(d.valid);
  for (std::size_t i = 0; i < path.size(); ++i) {
    CHECK((d.path_m[i] - tilted.conjugate() * path[i]).norm() < 1e-12);
  }
}

TEST_CASE("point 0 and the points from n_transition on are the exact transform",
          "[pose_correction]") {
  const double roll = 0.2, pitch = 0.05, yaw = 0.3;
  const Eigen::Quaterniond q_d = aligned_from_lidar(roll, pitch, yaw);
  const auto path = floor_path(30, 1.7, -2.0, 150.0);
  const PoseCorrection c = correct_pose(path, roll, yaw, q_d);
  REQUIRE(c.valid);
  const std::size_t n_t = c.transition_points;
  REQUIRE(n_t == transition_point_count(30, 0.3 * yaw));
  REQUIRE(n_t > 2);
  CHECK((c.path_m[0] - q_d.conjugate() * path[0]).norm() < 1e-12);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double moved = (c.path_m[i] - q_d.conjugate() * path[i]).norm();
    if (i < n_t) {
      CHECK(moved > 1e-3);
    } else {
      CHECK(moved == 0.0);  // the same expression as stage 1's map
    }
  }
}

TEST_CASE("every point against an independent matrix implementation", "[pose_correction]") {
  const double roll = -0.25, pitch = 0.1, yaw = -0.4;
  const PoseCorrectionParams params;
  const Eigen::Quaterniond q_d = aligned_from_lidar(roll, pitch, yaw);
  const auto path = floor_path(40, 1.25, 1.0);
  const PoseCorrection c = correct_pose(path, roll, yaw, q_d, params);
  REQUIRE(c.valid);
  const double n_t = static_cast<double>(c.transition_points);
  const Eigen::Matrix3d exact = (rot_z(yaw) * rot_y(pitch) * rot_x(roll)).transpose();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double ramp = std::max(0.0, 1.0 - static_cast<double>(i) / n_t);
    const double psi = params.yaw_shrink * yaw * ramp;
    const double phi = params.roll_shrink * roll * ramp;
    const Eigen::Matrix3d m = (rot_z(yaw - psi) * rot_y(pitch) * rot_x(roll - phi)).transpose();
    const Eigen::Vector3d expected = exact * path[0] + m * (path[i] - path[0]);
    CHECK((c.path_m[i] - expected).norm() < 1e-10);
  }
}

TEST_CASE("the first segment turns towards the vehicle by f_yaw * yaw (1 - 1/n_t)",
          "[pose_correction]") {
  for (double yaw : {0.35, -0.35, 0.1, -0.6}) {
    const auto path = floor_path(28, 1.76);
    const Eigen::Quaterniond q_d = aligned_from_lidar(0.0, 0.0, yaw);
    const PoseCorrection c = correct_pose(path, 0.0, yaw, q_d);
    REQUIRE(c.valid);
    const double n_t = static_cast<double>(c.transition_points);
    const double exact = heading(q_d.conjugate() * path[0], q_d.conjugate() * path[1]);
    const double corrected = heading(c.path_m[0], c.path_m[1]);
    CHECK(exact == Approx(-yaw));  // a LiDAR turned left sees the tunnel to its right
    CHECK(corrected - exact == Approx(0.3 * yaw * (1.0 - 1.0 / n_t)));
    CHECK(std::abs(corrected) < std::abs(exact));  // closer to the vehicle's heading
    // Straight path, no roll or pitch: the offset from the exact path is the chord of
    // the turn about p_0, 2 sin(psi_i / 2) |p_i - p_0|; its largest is near
    // psi_0 L / 4, L = n_t * step.
    double largest = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const double psi = transition_angle_rad(0.3 * yaw, i, c.transition_points);
      const double offset = (c.path_m[i] - q_d.conjugate() * path[i]).norm();
      CHECK(offset ==
            Approx(2.0 * std::abs(std::sin(0.5 * psi)) * (path[i] - path[0]).norm()).margin(1e-12));
      largest = std::max(largest, offset);
    }
    CHECK(largest == Approx(0.3 * std::abs(yaw) * n_t * 1.76 / 4.0).epsilon(0.02));
  }
}

TEST_CASE("continuous: no jump between consecutive points, none at n_transition",
          "[pose_correction]") {
  struct Case {
    double roll, pitch, yaw, y0, radius;
  };
  for (const Case& k : {Case{0.0, 0.0, 0.35, 0.0, 0.0}, Case{0.3, -0.05, -0.5, 3.0, 150.0},
                        Case{-0.2, 0.1, 0.6, -2.5, 80.0}}) {
    const double step = 1.5;
    const auto path = floor_path(34, step, k.y0, k.radius);
    const Eigen::Quaterniond q_d = aligned_from_lidar(k.roll, k.pitch, k.yaw);
    const PoseCorrection c = correct_pose(path, k.roll, k.yaw, q_d);
    REQUIRE(c.valid);
    const std::size_t n_t = c.transition_points;
    const double angles = std::abs(c.yaw_adjusted_rad) + std::abs(c.roll_adjusted_rad);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const double before = (path[i + 1] - path[i]).norm();
      const double after = (c.path_m[i + 1] - c.path_m[i]).norm();
      // the bound of the header: at most a fraction `angles` of a step longer or shorter
      CHECK(std::abs(after - before) <= angles * before + 1e-12);
      CHECK(after < 1.5 * step);
    }
    // At the seam the last corrected point is within (angles / n_t) |p - p_0| of the
    // exact one: far less than a step (the prototype's q_theta -> identity, q_0 = q_d^-1
    // would jump by about yaw * 25 m here).
    const std::size_t last = n_t - 1;
    const double seam = (c.path_m[last] - q_d.conjugate() * path[last]).norm();
    CHECK(seam <= angles / static_cast<double>(n_t) * (path[last] - path[0]).norm() + 1e-12);
    CHECK(seam < 0.25 * step);
  }
}

TEST_CASE("the pipeline's own q_d (fuse_yaw of roll_pitch_from_specific_force) is accepted",
          "[pose_correction]") {
  const Eigen::Vector3d f(-0.4, 1.1, 9.7);  // pitched and rolled
  const RollPitch rp = roll_pitch_from_specific_force(f);
  const double yaw = -0.2;
  const Eigen::Quaterniond q_d = fuse_yaw(rp.level_from_lidar, yaw);
  const PoseCorrection c = correct_pose(floor_path(17), rp.roll_rad, yaw, q_d);
  CHECK(c.valid);
  CHECK(c.reason.empty());
  // the wrong roll sign is refused: the angles must be those q_d was built from
  const PoseCorrection wrong = correct_pose(floor_path(17), -rp.roll_rad, yaw, q_d);
  CHECK_FALSE(wrong.valid);
  CHECK_THAT(wrong.reason, Catch::Contains("pass the angles it was built from"));
}

TEST_CASE("short paths and bad input", "[pose_correction]") {
  const Eigen::Quaterniond q_d = aligned_from_lidar(0.1, 0.0, 0.2);
  const PoseCorrection empty = correct_pose({}, 0.1, 0.2, q_d);
  CHECK(empty.valid);
  CHECK(empty.path_m.empty());
  CHECK(empty.transition_points == 0);
  for (std::size_t n : {1, 2, 3}) {  // n_t = 1: only point 0, the rotation centre
    const auto path = floor_path(n);
    const PoseCorrection c = correct_pose(path, 0.1, 0.2, q_d);
    REQUIRE(c.valid);
    CHECK(c.transition_points == 1);
    for (std::size_t i = 0; i < n; ++i)
      CHECK((c.path_m[i] - q_d.conjugate() * path[i]).norm() < 1e-12);
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto path = floor_path(10);
  PoseCorrection c = correct_pose(path, nan, 0.2, q_d);
  CHECK_FALSE(c.valid);
  CHECK(c.path_m.empty());
  CHECK_THAT(c.reason, Catch::StartsWith("roll_rad = nan"));
  c = correct_pose(path, 0.1, 0.2, Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0));
  CHECK_FALSE(c.valid);
  CHECK_THAT(c.reason, Catch::Contains("is not a unit quaternion"));
  auto holed = path;
  holed[4].y() = std::numeric_limits<double>::infinity();
  c = correct_pose(holed, 0.1, 0.2, q_d);
  CHECK_FALSE(c.valid);
  CHECK_THAT(c.reason, Catch::StartsWith("path point 4 = (") && Catch::Contains("is not finite"));
  PoseCorrectionParams bad;
  bad.roll_shrink = nan;
  c = correct_pose(path, 0.1, 0.2, q_d, bad);
  CHECK_FALSE(c.valid);
  CHECK(c.reason == "parameters: pose_correction.roll_shrink = nan is outside [0, 1]");
}

TEST_CASE("PoseCorrectionParams::validate", "[pose_correction][params]") {
  CHECK(PoseCorrectionParams{}.validate().empty());
  PoseCorrectionParams p;
  CHECK(p.yaw_shrink == 0.3);
  CHECK(p.roll_shrink == 0.1);
  p.yaw_shrink = 1.5;
  CHECK(p.validate() == "pose_correction.yaw_shrink = 1.5 is outside [0, 1]");
  p = {};
  p.yaw_shrink = std::numeric_limits<double>::quiet_NaN();
  CHECK(p.validate() == "pose_correction.yaw_shrink = nan is outside [0, 1]");
  p = {};
  p.roll_shrink = -0.1;
  CHECK(p.validate() == "pose_correction.roll_shrink = -0.1 is outside [0, 1]");
  p = {};
  p.yaw_shrink = 0.0;
  p.roll_shrink = 1.0;
  CHECK(p.validate().empty());
}

}  // namespace
}  // namespace flisp::ugv
