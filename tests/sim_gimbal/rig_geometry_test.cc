// The rig's frame chain: pan and tilt senses, optical axes, mounting offsets.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/sim_gimbal/rig_geometry.h"
#include "components/sim_gimbal/uav_appearance.h"

namespace flisp::sim {
namespace {

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() < 1e-9; }

TEST_CASE("pan turns the head counter-clockwise, tilt raises it", "[sim_gimbal]") {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  CHECK(near(RigGeometry::gimbal_base_from_head(M_PI / 2, 0.0) * x, Eigen::Vector3d::UnitY()));
  CHECK(near(RigGeometry::gimbal_base_from_head(0.0, M_PI / 2) * x, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d d = RigGeometry::gimbal_base_from_head(M_PI / 2, 0.3).linear() * x;
  CHECK(near(d, Eigen::Vector3d(0.0, std::cos(0.3), std::sin(0.3))));
}

TEST_CASE("the camera's optical z looks along the head, x right, y down", "[sim_gimbal]") {
  const RigGeometry rig;
  const Eigen::Matrix3d r = rig.head_from_camera_optical().linear();
  CHECK(near(r.col(2), Eigen::Vector3d::UnitX()));
  CHECK(near(r.col(0), -Eigen::Vector3d::UnitY()));
  CHECK(near(r.col(1), -Eigen::Vector3d::UnitZ()));
}

TEST_CASE("sensor poses follow the UGV, the mount and the offsets", "[sim_gimbal]") {
  RigGeometry rig;
  rig.mount_position = {0.2, 0.0, 1.15};
  rig.camera_position = {0.06, 0.0, 0.04};
  Eigen::Isometry3d ugv = Eigen::Isometry3d::Identity();
  ugv.translate(Eigen::Vector3d(10.0, 2.0, 0.0));
  ugv.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const RigPoses p = rig_poses(rig, ugv, 0.0, 0.0);
  CHECK(near(p.world_from_head.translation(), Eigen::Vector3d(10.0, 2.2, 1.15)));
  CHECK(near(p.world_from_camera_optical.translation(), Eigen::Vector3d(10.0, 2.26, 1.19)));
  CHECK(near(p.world_from_camera_optical.linear().col(2), Eigen::Vector3d::UnitY()));
  CHECK(near(p.world_from_livox.linear().col(0), Eigen::Vector3d::UnitY()));
}

TEST_CASE("the marker faces backwards and down, in ArUco's corner order", "[sim_gimbal]") {
  MarkerPlacement m;
  m.pitch_rad = M_PI / 6;
  m.centre = Eigen::Vector3d::Zero();
  const Eigen::Isometry3d t = body_from_marker(m);
  CHECK(near(t.linear().col(2), Eigen::Vector3d(-std::cos(M_PI / 6), 0.0, -std::sin(M_PI / 6))));
  CHECK(t.linear().determinant() == Approx(1.0));
  const auto c = marker_corners(m, Eigen::Isometry3d::Identity());
  // Seen from behind (from -x): top-left is on the viewer's left (+y) and up.
  CHECK(c[0].y() > 0.0);
  CHECK(c[0].z() > 0.0);
  CHECK(c[1].y() < 0.0);
  CHECK(c[2].z() < 0.0);
  CHECK((c[0] - c[1]).norm() == Approx(m.side_m));
}

}  // namespace
}  // namespace flisp::sim
