// The UAV's state in the UGV's odom from a pose in odom or relative to the
// UGV's base_link, and body-frame setpoints that mean the same velocity in
// the world however far the odometry has drifted from it.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/controllers/uav_state_in_odom.h"

namespace flisp::control {
namespace {

Eigen::Isometry3d pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

TEST_CASE("a pose given in odom is the state as it is", "[uav_state]") {
  const UavState s =
      uav_state_in_odom(Eigen::Isometry3d::Identity(), pose(4, -2, 3, 0.5), {1.0, 0.0, 0.2});
  CHECK(s.position.isApprox(Eigen::Vector3d(4, -2, 3)));
  CHECK(s.velocity.isApprox(Eigen::Vector3d(std::cos(0.5), std::sin(0.5), 0.2)));
  CHECK(s.yaw_rad == Approx(0.5));
}

TEST_CASE("a pose relative to the UGV is composed with the UGV's pose in odom", "[uav_state]") {
  // The UGV at (2, 1) facing 0.5 rad; the UAV 1 m ahead of it, 3 m up, turned 0.25 rad more.
  const UavState s = uav_state_in_odom(pose(2, 1, 0, 0.5), pose(1, 0, 3, 0.25), {1.0, 0.0, 0.0});
  CHECK(s.position.isApprox(Eigen::Vector3d(2 + std::cos(0.5), 1 + std::sin(0.5), 3)));
  CHECK(s.velocity.isApprox(Eigen::Vector3d(std::cos(0.75), std::sin(0.75), 0)));
  CHECK(s.yaw_rad == Approx(0.75));
}

TEST_CASE("body setpoints from a drifted odom are the intended world velocity", "[uav_state]") {
  // The odometry has drifted: odom is world turned by 0.3 rad and shifted. The
  // tracker gives the UAV relative to the UGV (truth); the UGV's pose in odom
  // is its odometry. The command computed in odom, sent in the UAV's body,
  // is flown in the world as the odom velocity turned into the world.
  const Eigen::Isometry3d world_from_odom = pose(10.0, -1.5, 0.0, 0.3);
  const Eigen::Isometry3d world_from_ugv = pose(14.0, 0.5, 0.0, 0.1);
  const Eigen::Isometry3d world_from_uav = pose(15.0, 0.0, 3.0, -0.4);
  const Eigen::Isometry3d odom_from_ugv = world_from_odom.inverse() * world_from_ugv;
  const UavState s = uav_state_in_odom(odom_from_ugv, world_from_ugv.inverse() * world_from_uav,
                                       Eigen::Vector3d::Zero());
  CHECK((world_from_odom * s.position).isApprox(world_from_uav.translation()));
  const Eigen::Vector3d command_in_odom(0.8, -0.6, 0.3);
  const Eigen::Vector3d body = odom_to_body_velocity(command_in_odom, s.yaw_rad);
  CHECK(body.z() == Approx(0.3));
  const Eigen::Vector3d flown = Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitZ()) * body;
  CHECK(flown.isApprox(world_from_odom.linear() * command_in_odom));
}

}  // namespace
}  // namespace flisp::control
