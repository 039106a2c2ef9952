// The tracker's own rig calibration and camera model against the simulator's
// (same defaults, same frames), and pointing angles.
#include <catch2/catch.hpp>

#include <cmath>

#include "components/gimbal_tracker/camera_intrinsics.h"
#include "components/gimbal_tracker/marker_placement.h"
#include "components/gimbal_tracker/rig_calibration.h"
#include "components/sim_gimbal/camera_model.h"
#include "components/sim_gimbal/rig_geometry.h"
#include "components/sim_gimbal/uav_appearance.h"

namespace flisp::tracker {
namespace {

TEST_CASE("the calibration's frames are the simulated rig's", "[gimbal_tracker]") {
  const RigCalibration rig;
  const sim::RigGeometry sim_rig;
  for (double pan : {-2.0, 0.0, 0.7}) {
    for (double tilt : {-0.3, 0.0, 1.2}) {
      const sim::RigPoses poses = sim::rig_poses(sim_rig, Eigen::Isometry3d::Identity(), pan, tilt);
      CHECK((rig.base_from_camera(pan, tilt).matrix() - poses.world_from_camera_optical.matrix())
                .norm() < 1e-12);
      CHECK((rig.base_from_livox(pan, tilt).matrix() - poses.world_from_livox.matrix()).norm() < 1e-12);
    }
  }
  CHECK((body_from_marker(MarkerPlacement{}).matrix() -
         sim::body_from_marker(sim::MarkerPlacement{}).matrix())
            .norm() < 1e-12);
}

TEST_CASE("pixel rays invert the simulated camera's projection", "[gimbal_tracker]") {
  const CameraIntrinsics camera;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.0, 0.0, 5.0), Eigen::Vector3d(2.0, -1.5, 4.0),
                                  Eigen::Vector3d(-3.0, 2.0, 5.0)}) {
    const Eigen::Vector2d pixel = *sim::project(sim::CameraIntrinsics{}, p);
    CHECK((*project(camera, p) - pixel).norm() < 1e-9);
    CHECK((pixel_ray(camera, pixel) - p.normalized()).norm() < 1e-6);
  }
}

TEST_CASE("pointing angles aim the head's x axis at the target", "[gimbal_tracker]") {
  RigCalibration rig;
  rig.mount_yaw_rad = 0.3;
  const Eigen::Vector3d target(6.0, 3.0, 4.0);
  const PointingAngles a = pointing_at(rig, target);
  const Eigen::Isometry3d head = rig.base_from_head(a.pan_rad, a.tilt_rad);
  const Eigen::Vector3d axis = head.linear().col(0);
  CHECK((axis - (target - head.translation()).normalized()).norm() < 1e-12);
  CHECK(wrap_angle(3.0 * M_PI) == Approx(M_PI));
  CHECK(wrap_angle(-M_PI) == Approx(M_PI));
}

}  // namespace
}  // namespace flisp::tracker
