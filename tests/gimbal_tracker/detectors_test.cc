// The camera detectors on the simulator's own images (sim::CameraRenderer):
// the ArUco marker's centre, PnP range and the UAV's position from it, far
// markers found by the enlarged crop, the bright-blob fallback, and nothing
// where there is nothing (no UAV, another marker id).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "components/gimbal_tracker/blob_detector.h"
#include "components/gimbal_tracker/marker_detector.h"
#include "components/gimbal_tracker/marker_placement.h"
#include "components/sim_gimbal/camera_renderer.h"
#include "components/sim_gimbal/camera_model.h"

namespace flisp::tracker {
namespace {

// The camera at the origin looking along +x (optical z), the UAV `ahead` m in
// front and `up` m above, level, heading away.
struct Scene {
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_uav = Eigen::Isometry3d::Identity();
  sim::MonoImage image;

  Scene(double ahead, double up, double sideways, int marker_id = 7, bool uav = true) {
    Eigen::Matrix3d r;
    r.col(0) = -Eigen::Vector3d::UnitY();
    r.col(1) = -Eigen::Vector3d::UnitZ();
    r.col(2) = Eigen::Vector3d::UnitX();
    world_from_camera.linear() = r;
    world_from_uav.translation() = Eigen::Vector3d(ahead, sideways, up);
    sim::RenderParams params;
    params.marker_id = marker_id;
    const sim::CameraRenderer renderer(params);
    image = renderer.render(world_from_camera,
                            uav ? std::optional<Eigen::Isometry3d>(world_from_uav) : std::nullopt, 3);
  }
  MonoImageView view() const { return {image.width, image.height, image.width, image.data.data()}; }
  Eigen::Vector3d marker_in_camera() const {
    return world_from_camera.inverse() * world_from_uav * MarkerPlacement{}.centre;
  }
  Eigen::Vector2d marker_pixel() const {
    return *sim::project(sim::CameraIntrinsics{}, marker_in_camera());
  }
};

TEST_CASE("the marker's centre and range at 4 m, and the UAV's body from its pose", "[gimbal_tracker]") {
  const Scene scene(4.0, 0.8, 0.3);
  const MarkerDetector detector{MarkerDetectorParams{}, CameraIntrinsics{}};
  const std::optional<MarkerObservation> o = detector.detect(scene.view(), std::nullopt);
  REQUIRE(o);
  CHECK((o->centre_px - scene.marker_pixel()).norm() < 0.5);
  REQUIRE_FALSE(o->camera_from_marker.empty());
  const double range = o->camera_from_marker[0].translation().norm();
  CHECK(range == Approx(scene.marker_in_camera().norm()).epsilon(0.03));
  // One of the two planar solutions puts the body where it is.
  double best = 1e9;
  for (const Eigen::Isometry3d& m : o->camera_from_marker) {
    const Eigen::Isometry3d body = m * body_from_marker(MarkerPlacement{}).inverse();
    best = std::min(best, (body.translation() -
                           (scene.world_from_camera.inverse() * scene.world_from_uav).translation())
                              .norm());
  }
  CHECK(best < 0.12);
}

TEST_CASE("a marker at 8 m is read in the crop around the hint", "[gimbal_tracker]") {
  const Scene scene(8.0, 1.5, -0.4);
  const MarkerDetector detector{MarkerDetectorParams{}, CameraIntrinsics{}};
  const double side = 507.2 * 0.2 / scene.marker_in_camera().z();
  // The hint a few pixels off, as a prediction is.
  const std::optional<MarkerObservation> o =
      detector.detect(scene.view(), MarkerHint{scene.marker_pixel() + Eigen::Vector2d(3.0, -2.0), side});
  REQUIRE(o);
  INFO("centre error " << (o->centre_px - scene.marker_pixel()).norm() << " px");
  CHECK((o->centre_px - scene.marker_pixel()).norm() < 0.5);
  CHECK(o->side_px == Approx(side).epsilon(0.15));
}

TEST_CASE("no marker in an empty image or with another id", "[gimbal_tracker]") {
  const MarkerDetector detector{MarkerDetectorParams{}, CameraIntrinsics{}};
  CHECK_FALSE(detector.detect(Scene(4.0, 0.8, 0.0, 7, false).view(), std::nullopt));
  CHECK_FALSE(detector.detect(Scene(4.0, 0.8, 0.0, 9).view(), std::nullopt));
  MarkerDetectorParams bad;
  bad.marker_id = 60;
  CHECK_THROWS_WITH(MarkerDetector(bad, CameraIntrinsics{}), Catch::Contains("outside DICT_4X4_50"));
}

TEST_CASE("the bright blob is the plate: its centroid is the marker's centre", "[gimbal_tracker]") {
  const Scene scene(15.0, 1.5, 0.5);
  const std::optional<Blob> any = detect_bright_blob(scene.view(), BlobDetectorParams{}, std::nullopt);
  REQUIRE(any);
  INFO("centroid error " << (any->centroid_px - scene.marker_pixel()).norm() << " px");
  CHECK((any->centroid_px - scene.marker_pixel()).norm() < 1.0);
  const std::optional<Blob> near = detect_bright_blob(
      scene.view(), BlobDetectorParams{}, BlobHint{scene.marker_pixel() + Eigen::Vector2d(4, 4), 15.0, 0.0});
  REQUIRE(near);
  CHECK((near->centroid_px - any->centroid_px).norm() < 1e-9);
  // Far from the hint: not taken.
  CHECK_FALSE(detect_bright_blob(scene.view(), BlobDetectorParams{},
                                 BlobHint{scene.marker_pixel() + Eigen::Vector2d(60, 0), 15.0, 0.0}));
  CHECK_FALSE(detect_bright_blob(Scene(15.0, 1.5, 0.5, 7, false).view(), BlobDetectorParams{},
                                 std::nullopt));
}

TEST_CASE("a blinded frame has no blob, and a near plate is found whole in its crop", "[gimbal_tracker]") {
  // At 3 m the plate is some 50 px across, more than the hint's radius.
  const Scene near(3.0, 1.0, 0.0);
  const double side = sim::CameraIntrinsics{}.fx * 0.2 / near.marker_in_camera().z();
  const BlobHint hint{near.marker_pixel() + Eigen::Vector2d(3, -2), 14.0, side * side * 1.26};
  const std::optional<Blob> blob = detect_bright_blob(near.view(), BlobDetectorParams{}, hint);
  REQUIRE(blob);
  CHECK((blob->centroid_px - near.marker_pixel()).norm() < 3.0);
  // A light in the lens: every pixel at 255. Nothing in it is a plate, though
  // the crop around the prediction is as bright and as big as one.
  sim::MonoImage blinded = near.image;
  std::fill(blinded.data.begin(), blinded.data.end(), uint8_t{255});
  const MonoImageView view{blinded.width, blinded.height, blinded.width, blinded.data.data()};
  CHECK_FALSE(detect_bright_blob(view, BlobDetectorParams{}, hint));
  CHECK_FALSE(detect_bright_blob(view, BlobDetectorParams{}, std::nullopt));
}

}  // namespace
}  // namespace flisp::tracker
