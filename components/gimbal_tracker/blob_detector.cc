#include "components/gimbal_tracker/blob_detector.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace flisp::tracker {
namespace {

// Expected and found areas differ by the plate's unknown tilt and the
// threshold eating into its edge.
constexpr double kAreaFactor = 4.0;

}  // namespace

std::optional<Blob> detect_bright_blob(const MonoImageView& image, const BlobDetectorParams& params,
                                       const std::optional<BlobHint>& hint) {
  const cv::Mat gray(static_cast<int>(image.height), static_cast<int>(image.width), CV_8U,
                     const_cast<uint8_t*>(image.data), image.step);
  cv::Rect roi(0, 0, gray.cols, gray.rows);
  if (hint) {  // only the hint's neighbourhood can hold the answer, with the plate around its centre
    const double plate_px = hint->area_px > 0.0 ? std::sqrt(kAreaFactor * hint->area_px) : 0.0;
    const int r = static_cast<int>(std::ceil(hint->radius_px + plate_px)) + 2;
    roi &= cv::Rect(static_cast<int>(hint->centre_px.x()) - r, static_cast<int>(hint->centre_px.y()) - r,
                    2 * r + 1, 2 * r + 1);
    if (roi.empty()) return std::nullopt;
  }
  cv::Mat bright;
  cv::threshold(gray(roi), bright, params.threshold, 255, cv::THRESH_BINARY);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bright, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);

  std::optional<Blob> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (const auto& contour : contours) {
    // A bright region cut by the crop's or the image's edge is not a whole
    // plate: a lit wall, a lamp, or a blinded frame where every pixel is bright.
    const cv::Rect box = cv::boundingRect(contour);
    if (box.x == 0 || box.y == 0 || box.x + box.width == roi.width || box.y + box.height == roi.height) {
      continue;
    }
    const cv::Moments m = cv::moments(contour);
    // A contour's area misses half of its boundary pixels: count them back.
    const double area = m.m00 + 0.5 * cv::arcLength(contour, true);
    if (m.m00 <= 0.0 || area < params.min_area_px || area > params.max_area_px) continue;
    const Eigen::Vector2d c(m.m10 / m.m00 + roi.x, m.m01 / m.m00 + roi.y);
    double score = -area;
    if (hint) {
      const double distance = (c - hint->centre_px).norm();
      if (distance > hint->radius_px) continue;
      if (hint->area_px > 0.0 &&
          (area > kAreaFactor * hint->area_px || area * kAreaFactor < hint->area_px)) {
        continue;
      }
      score = distance;
    }
    if (score < best_score) {
      best_score = score;
      best = Blob{c, area};
    }
  }
  return best;
}

}  // namespace flisp::tracker
