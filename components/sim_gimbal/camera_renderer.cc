#include "components/sim_gimbal/camera_renderer.h"

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/aruco_markers/aruco_dictionaries.h"
#include "components/sim_gimbal/seed_mix.h"

namespace flisp::sim {
namespace {

// Texture resolution of the marker: enough that warping never magnifies it
// much at tracking distances.
constexpr int kPixelsPerCell = 16;
// Points nearer than this in front of the camera are not drawn.
constexpr double kNearM = 0.05;
// fillConvexPoly's fractional bits: the silhouette is drawn to 1/16 pixel.
constexpr int kShift = 4;

}  // namespace

struct CameraRenderer::Impl {
  RenderParams params;
  cv::Mat texture;  // marker plate (quiet zone included), already at its grey levels
  double plate_scale = 1.0;  // plate side / black square side
  // Drawing happens on an undistorted canvas, then cv::remap bends it into the
  // camera's image; the canvas is larger than the image where barrel
  // distortion pulls in more of the scene.
  cv::Point2d canvas_offset{0.0, 0.0};  // canvas pixel = pinhole pixel - offset
  cv::Size canvas_size;
  cv::Mat map_x, map_y;  // image pixel -> canvas pixel; empty without distortion

  explicit Impl(const RenderParams& p) : params(p) {
    const int size = flisp::aruco::aruco_dictionary_size(p.dictionary);
    if (p.marker_id < 0 || p.marker_id >= size) {
      throw std::invalid_argument("marker id " + std::to_string(p.marker_id) + " is outside " +
                                  p.dictionary + " (0.." + std::to_string(size - 1) + ")");
    }
    make_texture();
    make_distortion_maps();
  }

  void make_texture() {
    const cv::Ptr<cv::aruco::Dictionary> dictionary =
        cv::aruco::getPredefinedDictionary(flisp::aruco::aruco_dictionary_id(params.dictionary));
    const int cells = dictionary->markerSize + 2;  // the code and its black border
    cv::Mat marker;
    cv::aruco::drawMarker(dictionary, params.marker_id, cells * kPixelsPerCell, marker, 1);
    const int quiet = params.quiet_zone_cells * kPixelsPerCell;
    cv::copyMakeBorder(marker, marker, quiet, quiet, quiet, quiet, cv::BORDER_CONSTANT,
                       cv::Scalar(255));
    const double gain = (params.marker_white - params.marker_black) / 255.0;
    marker.convertTo(texture, CV_8U, gain, params.marker_black);
    plate_scale = static_cast<double>(cells + 2 * params.quiet_zone_cells) / cells;
  }

  void make_distortion_maps() {
    const CameraIntrinsics& c = params.camera;
    const cv::Size image(static_cast<int>(c.width), static_cast<int>(c.height));
    if (!c.distorted()) {
      canvas_size = image;
      return;
    }
    map_x.create(image, CV_32F);
    map_y.create(image, CV_32F);
    double min_x = 0.0, min_y = 0.0, max_x = image.width - 1.0, max_y = image.height - 1.0;
    for (int v = 0; v < image.height; ++v) {
      for (int u = 0; u < image.width; ++u) {
        const Eigen::Vector2d n =
            undistort(c, {(u - c.cx) / c.fx, (v - c.cy) / c.fy});
        const double x = c.fx * n.x() + c.cx;
        const double y = c.fy * n.y() + c.cy;
        map_x.at<float>(v, u) = static_cast<float>(x);
        map_y.at<float>(v, u) = static_cast<float>(y);
        min_x = std::min(min_x, x);
        min_y = std::min(min_y, y);
        max_x = std::max(max_x, x);
        max_y = std::max(max_y, y);
      }
    }
    canvas_offset = {std::floor(min_x) - 2.0, std::floor(min_y) - 2.0};
    canvas_size = cv::Size(static_cast<int>(std::ceil(max_x - canvas_offset.x)) + 3,
                           static_cast<int>(std::ceil(max_y - canvas_offset.y)) + 3);
    map_x -= canvas_offset.x;
    map_y -= canvas_offset.y;
  }

  // Pinhole projection onto the canvas (the distortion comes with the remap).
  cv::Point2d to_canvas(const Eigen::Vector3d& p) const {
    const CameraIntrinsics& c = params.camera;
    return {c.fx * p.x() / p.z() + c.cx - canvas_offset.x,
            c.fy * p.y() / p.z() + c.cy - canvas_offset.y};
  }

  void draw_body(cv::Mat& canvas, const Eigen::Isometry3d& camera_from_uav) const {
    const Eigen::Vector3d& h = params.uav.half_extents;
    std::vector<cv::Point2f> corners;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p = camera_from_uav * Eigen::Vector3d((i & 1) ? h.x() : -h.x(),
                                                                  (i & 2) ? h.y() : -h.y(),
                                                                  (i & 4) ? h.z() : -h.z());
      if (p.z() < kNearM) return;  // straddles the camera: not drawn
      const cv::Point2d q = to_canvas(p);
      corners.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
    }
    std::vector<cv::Point2f> hull;
    cv::convexHull(corners, hull);
    std::vector<cv::Point> fixed;
    for (const cv::Point2f& q : hull) {
      fixed.emplace_back(cvRound(q.x * (1 << kShift)), cvRound(q.y * (1 << kShift)));
    }
    cv::fillConvexPoly(canvas, fixed, cv::Scalar(params.body_level), cv::LINE_AA, kShift);
  }

  void draw_marker(cv::Mat& canvas, const Eigen::Isometry3d& camera_from_uav) const {
    const Eigen::Isometry3d camera_from_marker =
        camera_from_uav * body_from_marker(params.uav.marker);
    // Seen from behind, the plate hides the marker.
    const Eigen::Vector3d normal = camera_from_marker.linear().col(2);
    if (normal.dot(-camera_from_marker.translation()) <= 0.0) return;
    const std::array<Eigen::Vector3d, 4> plate =
        marker_corners(params.uav.marker, camera_from_uav, plate_scale);
    std::array<cv::Point2f, 4> target;
    for (int i = 0; i < 4; ++i) {
      if (plate[i].z() < kNearM) return;
      const cv::Point2d q = to_canvas(plate[i]);
      target[i] = cv::Point2f(static_cast<float>(q.x), static_cast<float>(q.y));
    }
    // Pixel centres are integers: the texture's outer edges lie half a pixel out.
    const float w = static_cast<float>(texture.cols) - 0.5f;
    const float hgt = static_cast<float>(texture.rows) - 0.5f;
    const std::array<cv::Point2f, 4> source = {cv::Point2f(-0.5f, -0.5f), cv::Point2f(w, -0.5f),
                                               cv::Point2f(w, hgt), cv::Point2f(-0.5f, hgt)};
    // Warp only where the plate lands.
    const cv::Rect bounds =
        cv::boundingRect(std::vector<cv::Point2f>(target.begin(), target.end())) &
        cv::Rect(0, 0, canvas.cols, canvas.rows);
    if (bounds.area() == 0) return;
    for (cv::Point2f& t : target) t -= cv::Point2f(static_cast<float>(bounds.x),
                                                   static_cast<float>(bounds.y));
    const cv::Mat homography = cv::getPerspectiveTransform(source.data(), target.data());
    cv::Mat roi = canvas(bounds);
    // BORDER_TRANSPARENT leaves the pixels outside the plate as they were.
    cv::warpPerspective(texture, roi, homography, roi.size(), cv::INTER_LINEAR,
                        cv::BORDER_TRANSPARENT);
  }

  MonoImage render(const Eigen::Isometry3d& world_from_camera,
                   const std::optional<Eigen::Isometry3d>& world_from_uav,
                   uint64_t frame_index) const {
    cv::Mat canvas(canvas_size, CV_8U, cv::Scalar(params.background_level));
    if (world_from_uav) {
      const Eigen::Isometry3d camera_from_uav = world_from_camera.inverse() * *world_from_uav;
      draw_body(canvas, camera_from_uav);
      draw_marker(canvas, camera_from_uav);
    }
    cv::Mat image;
    if (map_x.empty()) {
      image = canvas;
    } else {
      cv::remap(canvas, image, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                cv::Scalar(params.background_level));
    }
    cv::Mat noisy;
    image.convertTo(noisy, CV_32F);
    if (params.noise_sigma > 0.0) {
      cv::Mat noise(noisy.size(), CV_32F);
      cv::RNG rng(mix_seed(params.seed, frame_index));
      rng.fill(noise, cv::RNG::NORMAL, 0.0, params.noise_sigma);
      noisy += noise;
    }
    MonoImage out;
    out.width = params.camera.width;
    out.height = params.camera.height;
    out.data.resize(static_cast<std::size_t>(out.width) * out.height);
    cv::Mat wrapped(static_cast<int>(out.height), static_cast<int>(out.width), CV_8U,
                    out.data.data());
    noisy.convertTo(wrapped, CV_8U);  // rounds and saturates to 0..255
    return out;
  }
};

CameraRenderer::CameraRenderer(const RenderParams& params)
    : impl_(std::make_unique<Impl>(params)) {}
CameraRenderer::~CameraRenderer() = default;

MonoImage CameraRenderer::render(const Eigen::Isometry3d& world_from_camera_optical,
                                 const std::optional<Eigen::Isometry3d>& world_from_uav,
                                 uint64_t frame_index) const {
  return impl_->render(world_from_camera_optical, world_from_uav, frame_index);
}

}  // namespace flisp::sim
