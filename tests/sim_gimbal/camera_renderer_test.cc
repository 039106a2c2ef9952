// CameraRenderer: cv::aruco finds the marker where the camera model says it
// is; the image is dark with the configured noise; the same frame, the same
// image.
#include <catch2/catch.hpp>

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <optional>
#include <vector>

#include "components/sim_gimbal/camera_renderer.h"
#include "components/aruco_markers/aruco_dictionaries.h"
#include "components/sim_gimbal/rig_geometry.h"

namespace flisp::sim {
namespace {

Eigen::Isometry3d uav_at(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(p);
  t.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return t;
}

// The rig on a UGV at the origin, the head turned to look at `target`.
Eigen::Isometry3d camera_looking_at(const Eigen::Vector3d& target) {
  const RigGeometry rig;
  const Eigen::Vector3d base = rig.mount_position;
  const Eigen::Vector3d d = target - base;
  const double pan = std::atan2(d.y(), d.x());
  const double tilt = std::atan2(d.z(), std::hypot(d.x(), d.y()));
  return rig_poses(rig, Eigen::Isometry3d::Identity(), pan, tilt).world_from_camera_optical;
}

struct Detection {
  int id = -1;
  std::vector<cv::Point2f> corners;
};

// `refine_window_px` > 0: sub-pixel corner refinement with that half window.
std::vector<Detection> detect(const MonoImage& image, const std::string& dictionary,
                              int refine_window_px = 0) {
  cv::Mat mat(static_cast<int>(image.height), static_cast<int>(image.width), CV_8U,
              const_cast<uint8_t*>(image.data.data()));
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(flisp::aruco::aruco_dictionary_id(dictionary));
  // Default parameters: no corner refinement. (CORNER_REFINE_SUBPIX with its
  // default 5 px window snaps the corners of a small marker to the brighter
  // corners of its plate against the dark tunnel; see docs/components/sim_gimbal.md.)
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  if (refine_window_px > 0) {
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    params->cornerRefinementWinSize = refine_window_px;
  }
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(mat, dict, corners, ids, params);
  std::vector<Detection> found;
  for (std::size_t i = 0; i < ids.size(); ++i) found.push_back({ids[i], corners[i]});
  return found;
}

// Where the diagonals of a detected quadrilateral cross: the projection of the
// marker's centre (exactly, for a pinhole camera).
Eigen::Vector2d diagonal_crossing(const std::vector<cv::Point2f>& c) {
  const Eigen::Vector2d a(c[0].x, c[0].y), b(c[2].x, c[2].y), p(c[1].x, c[1].y), q(c[3].x, c[3].y);
  Eigen::Matrix2d m;
  m.col(0) = b - a;
  m.col(1) = p - q;
  const Eigen::Vector2d s = m.colPivHouseholderQr().solve(p - a);
  return a + s.x() * (b - a);
}

double region_stats(const MonoImage& image, int x0, int y0, int size, double* sigma) {
  double sum = 0.0, sum2 = 0.0;
  for (int y = y0; y < y0 + size; ++y) {
    for (int x = x0; x < x0 + size; ++x) {
      const double v = image.data[static_cast<std::size_t>(y) * image.width + x];
      sum += v;
      sum2 += v * v;
    }
  }
  const double n = static_cast<double>(size) * size;
  const double mean = sum / n;
  if (sigma != nullptr) *sigma = std::sqrt(sum2 / n - mean * mean);
  return mean;
}

void check_detected_where_projected(const RenderParams& params, const Eigen::Vector3d& uav_position,
                                    double uav_yaw, double tolerance_px) {
  const CameraRenderer renderer(params);
  const Eigen::Isometry3d uav = uav_at(uav_position, uav_yaw);
  const Eigen::Isometry3d camera = camera_looking_at(uav_position);
  const MonoImage image = renderer.render(camera, uav, 3);
  const std::vector<Detection> found = detect(image, params.dictionary);
  REQUIRE(found.size() == 1);
  CHECK(found[0].id == params.marker_id);

  const Eigen::Isometry3d camera_from_uav = camera.inverse() * uav;
  const auto expected_centre = project(params.camera, camera_from_uav * params.uav.marker.centre);
  REQUIRE(expected_centre);
  const Eigen::Vector2d centre = diagonal_crossing(found[0].corners);
  INFO("detected centre " << centre.transpose() << ", projected " << expected_centre->transpose());
  CHECK((centre - *expected_centre).norm() < tolerance_px);
  // Corner by corner, in ArUco's order: the marker is not mirrored or turned.
  const auto corners = marker_corners(params.uav.marker, camera_from_uav);
  for (int i = 0; i < 4; ++i) {
    const auto expected = project(params.camera, corners[i]);
    REQUIRE(expected);
    const Eigen::Vector2d got(found[0].corners[i].x, found[0].corners[i].y);
    INFO("corner " << i << ": detected " << got.transpose() << ", projected "
                   << expected->transpose());
    CHECK((got - *expected).norm() < 1.5 * tolerance_px);
  }
}

TEST_CASE("cv::aruco finds the marker id where the camera model projects its centre",
          "[sim_gimbal]") {
  RenderParams params;  // 720x540, barrel distortion, DICT_4X4_50 id 7
  SECTION("4 m ahead, 1.3 m above the camera") {
    check_detected_where_projected(params, {4.0, 0.0, 2.5}, 0.0, 1.0);
  }
  SECTION("7 m ahead, to the side, yawed") {
    check_detected_where_projected(params, {7.0, 1.5, 3.0}, 0.4, 1.0);
  }
  SECTION("near the image corner, where the distortion is strongest") {
    // The head looks at a point off the UAV: the UAV lands near the image's corner.
    const Eigen::Vector3d uav(4.0, 0.0, 2.5);
    const CameraRenderer renderer(params);
    const Eigen::Isometry3d camera = camera_looking_at({4.0, -2.2, 0.8});
    const Eigen::Isometry3d camera_from_uav = camera.inverse() * uav_at(uav, 0.0);
    const auto centre = project(params.camera, camera_from_uav * params.uav.marker.centre);
    REQUIRE(centre);
    CHECK(centre->x() < 130.0);
    CHECK(centre->y() < 110.0);
    const std::vector<Detection> found = detect(renderer.render(camera, uav_at(uav, 0.0), 0),
                                                params.dictionary);
    REQUIRE(found.size() == 1);
    CHECK((diagonal_crossing(found[0].corners) - *centre).norm() < 1.0);
  }
  SECTION("without distortion, another dictionary and id") {
    params.camera.k1 = params.camera.k2 = 0.0;
    params.dictionary = "DICT_6X6_250";
    params.marker_id = 123;
    params.uav.marker.side_m = 0.25;
    check_detected_where_projected(params, {5.0, -0.5, 2.8}, -0.2, 1.0);
  }
  SECTION("a marker on the underside, seen from nearly below") {
    params.uav.marker.pitch_rad = M_PI / 2;
    params.uav.marker.centre = {0.0, 0.0, -0.09};
    check_detected_where_projected(params, {2.0, 0.0, 4.5}, 0.0, 1.0);
  }
}

TEST_CASE("estimatePoseSingleMarkers returns the marker's pose in the camera frame",
          "[sim_gimbal]") {
  const RenderParams params;
  const CameraRenderer renderer(params);
  const Eigen::Vector3d p(3.5, 0.3, 2.4);
  const Eigen::Isometry3d uav = uav_at(p, 0.2);
  const Eigen::Isometry3d camera = camera_looking_at(p);
  // Refined corners (a window inside the 2-cell margin): unrefined ones sit on
  // the outer edge pixels and make the marker ~1 px too big, ~4 % too near.
  const std::vector<Detection> found =
      detect(renderer.render(camera, uav, 0), params.dictionary, 3);
  REQUIRE(found.size() == 1);
  const CameraIntrinsics& c = params.camera;
  const cv::Matx33d k(c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0);
  const cv::Vec4d distortion(c.k1, c.k2, c.p1, c.p2);
  std::vector<cv::Vec3d> rvecs, tvecs;
  cv::aruco::estimatePoseSingleMarkers(std::vector<std::vector<cv::Point2f>>{found[0].corners},
                                       static_cast<float>(params.uav.marker.side_m), k,
                                       distortion, rvecs, tvecs);
  REQUIRE(tvecs.size() == 1);
  const Eigen::Isometry3d expected = camera.inverse() * uav * body_from_marker(params.uav.marker);
  const Eigen::Vector3d t(tvecs[0][0], tvecs[0][1], tvecs[0][2]);
  INFO("estimated " << t.transpose() << ", true " << expected.translation().transpose());
  CHECK((t - expected.translation()).norm() < 0.05);  // 1.5 % of the range: ~0.4 px of a 28 px marker
  const Eigen::Vector3d r(rvecs[0][0], rvecs[0][1], rvecs[0][2]);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  // The face normal within a few degrees (a 20 px marker constrains it loosely).
  CHECK(rotation.col(2).dot(expected.linear().col(2)) > std::cos(10.0 * M_PI / 180.0));
  CHECK(rotation.col(0).dot(expected.linear().col(0)) > std::cos(10.0 * M_PI / 180.0));
}

TEST_CASE("the image is dark, with the configured noise, and the same for the same frame",
          "[sim_gimbal]") {
  RenderParams params;
  params.background_level = 10.0;
  params.noise_sigma = 4.0;
  const CameraRenderer renderer(params);
  const Eigen::Vector3d p(5.0, 0.0, 2.8);
  const Eigen::Isometry3d camera = camera_looking_at(p);
  const MonoImage a = renderer.render(camera, uav_at(p, 0.0), 11);
  REQUIRE(a.width == 720);
  REQUIRE(a.height == 540);
  REQUIRE(a.data.size() == 720u * 540u);
  double sigma = 0.0;
  const double corner_mean = region_stats(a, 10, 10, 150, &sigma);
  CHECK(corner_mean == Approx(10.0).margin(0.1));
  CHECK(sigma == Approx(4.0).margin(0.1));
  CHECK(region_stats(a, 0, 0, 540, nullptr) < 12.0);  // the whole left of the image: dark

  const MonoImage again = renderer.render(camera, uav_at(p, 0.0), 11);
  CHECK(again.data == a.data);
  const MonoImage next = renderer.render(camera, uav_at(p, 0.0), 12);
  CHECK(next.data != a.data);
  params.seed = 2;
  const MonoImage other_seed = CameraRenderer(params).render(camera, uav_at(p, 0.0), 11);
  CHECK(other_seed.data != a.data);
}

TEST_CASE("from in front the marker is hidden, the body still seen; no UAV, only noise",
          "[sim_gimbal]") {
  RenderParams params;
  params.noise_sigma = 0.0;
  const CameraRenderer renderer(params);
  const Eigen::Vector3d p(4.0, 0.0, 2.5);
  const Eigen::Isometry3d camera = camera_looking_at(p);
  const MonoImage facing = renderer.render(camera, uav_at(p, M_PI), 0);
  CHECK(detect(facing, params.dictionary).empty());
  const auto centre = project(params.camera, camera.inverse() * p);
  REQUIRE(centre);
  const std::size_t at = static_cast<std::size_t>(std::lround(centre->y())) * facing.width +
                         static_cast<std::size_t>(std::lround(centre->x()));
  CHECK(facing.data[at] == static_cast<uint8_t>(params.body_level));
  const MonoImage empty = renderer.render(camera, std::nullopt, 0);
  for (uint8_t v : empty.data) REQUIRE(v == static_cast<uint8_t>(params.background_level));
}

TEST_CASE("a marker id outside the dictionary is refused", "[sim_gimbal]") {
  RenderParams params;
  params.marker_id = 50;
  CHECK_THROWS_WITH(CameraRenderer(params), Catch::Contains("DICT_4X4_50 (0..49)"));
  CHECK(flisp::aruco::aruco_dictionary_size("DICT_5X5_250") == 250);
}

}  // namespace
}  // namespace flisp::sim
