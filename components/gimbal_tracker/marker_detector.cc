#include "components/gimbal_tracker/marker_detector.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "components/aruco_markers/aruco_dictionaries.h"

namespace flisp::tracker {
namespace {

// A crop spans this many expected marker sides each way: room for the
// prediction's error, the plate's margin and ArUco's thresholding windows.
constexpr double kCropSides = 4.0;
constexpr int kMinCropHalfPx = 32;

Eigen::Isometry3d isometry_of(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r.at<double>(i, j);
    t.translation()(i) = tvec.at<double>(i);
  }
  return t;
}

}  // namespace

struct MarkerDetector::Impl {
  MarkerDetectorParams params;
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  int cells = 0;  // of the marker, its black border included
  cv::Mat camera_matrix;
  cv::Mat distortion;

  Impl(const MarkerDetectorParams& p, const CameraIntrinsics& c) : params(p) {
    const int size = flisp::aruco::aruco_dictionary_size(p.dictionary);
    if (p.marker_id < 0 || p.marker_id >= size) {
      throw std::invalid_argument("marker id " + std::to_string(p.marker_id) + " is outside " +
                                  p.dictionary + " (0.." + std::to_string(size - 1) + ")");
    }
    dictionary = cv::aruco::getPredefinedDictionary(flisp::aruco::aruco_dictionary_id(p.dictionary));
    cells = dictionary->markerSize + 2;
    camera_matrix = (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
    distortion = (cv::Mat_<double>(1, 4) << c.k1, c.k2, c.p1, c.p2);
  }

  // Corners of the configured marker in `gray`, or none.
  std::optional<std::vector<cv::Point2f>> find(const cv::Mat& gray, double side_px) const {
    cv::Ptr<cv::aruco::DetectorParameters> detector = cv::aruco::DetectorParameters::create();
    // Subpixel refinement within the quiet zone (see MarkerDetectorParams):
    // a window of at most a third of its width, and at least 1 pixel.
    const double quiet_px = params.quiet_zone_cells * side_px / cells;
    const int window = static_cast<int>(std::floor(quiet_px / 3.0));
    if (window >= 1) {
      detector->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
      detector->cornerRefinementWinSize = std::min(window, 5);
    }
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(gray, dictionary, corners, ids, detector);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (ids[i] == params.marker_id) return corners[i];
    }
    return std::nullopt;
  }

  std::optional<std::vector<cv::Point2f>> find_near(const cv::Mat& image,
                                                    const MarkerHint& hint) const {
    const double side = std::max(hint.side_px, 1.0);
    const int half = std::max(kMinCropHalfPx, static_cast<int>(std::ceil(kCropSides * side)));
    const cv::Rect wanted(static_cast<int>(std::lround(hint.centre_px.x())) - half,
                          static_cast<int>(std::lround(hint.centre_px.y())) - half, 2 * half,
                          2 * half);
    const cv::Rect roi = wanted & cv::Rect(0, 0, image.cols, image.rows);
    if (roi.width < 8 || roi.height < 8) return std::nullopt;
    std::optional<std::vector<cv::Point2f>> corners = find(image(roi), side);
    if (!corners) return std::nullopt;
    for (cv::Point2f& q : *corners) q += cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
    return corners;
  }

  MarkerObservation observe(const std::vector<cv::Point2f>& corners) const {
    MarkerObservation o;
    double perimeter = 0.0;
    for (int i = 0; i < 4; ++i) {
      o.corners_px[i] = {corners[i].x, corners[i].y};
      perimeter += cv::norm(corners[(i + 1) % 4] - corners[i]);
    }
    o.side_px = perimeter / 4.0;
    // Centre: intersection of the diagonals 0-2 and 1-3.
    const Eigen::Vector2d a = o.corners_px[0], b = o.corners_px[2];
    const Eigen::Vector2d c = o.corners_px[1], d = o.corners_px[3];
    const Eigen::Vector2d r = b - a, s = d - c;
    const double denom = r.x() * s.y() - r.y() * s.x();
    const double t = std::abs(denom) > 1e-9 ? ((c - a).x() * s.y() - (c - a).y() * s.x()) / denom
                                            : 0.5;
    o.centre_px = a + t * r;

    const float h = static_cast<float>(0.5 * params.side_m);
    const std::vector<cv::Point3f> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat errors;
    cv::solvePnPGeneric(object, corners, camera_matrix, distortion, rvecs, tvecs, false,
                        cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(), errors);
    for (std::size_t i = 0; i < rvecs.size(); ++i) {
      o.camera_from_marker.push_back(isometry_of(rvecs[i], tvecs[i]));
      o.reprojection_error_px.push_back(errors.empty() ? 0.0 : errors.at<double>(static_cast<int>(i)));
    }
    return o;
  }
};

MarkerDetector::MarkerDetector(const MarkerDetectorParams& params, const CameraIntrinsics& camera)
    : impl_(std::make_unique<Impl>(params, camera)) {}

MarkerDetector::~MarkerDetector() = default;

std::optional<MarkerObservation> MarkerDetector::detect(const MonoImageView& image,
                                                        const std::optional<MarkerHint>& hint,
                                                        bool whole_image) const {
  const cv::Mat gray(static_cast<int>(image.height), static_cast<int>(image.width), CV_8U,
                     const_cast<uint8_t*>(image.data), image.step);
  std::optional<std::vector<cv::Point2f>> corners;
  if (hint) corners = impl_->find_near(gray, *hint);
  // The whole image at its own resolution: near markers, or far from the hint.
  if (!corners && (whole_image || !hint)) corners = impl_->find(gray, hint ? hint->side_px : 30.0);
  if (!corners) return std::nullopt;
  MarkerObservation o = impl_->observe(*corners);
  if (o.camera_from_marker.empty()) return std::nullopt;
  return o;
}

}  // namespace flisp::tracker
