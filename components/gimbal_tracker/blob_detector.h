// The fallback when the marker cannot be read (too far, blurred, dimly lit):
// the rig's illuminator makes the UAV's marker plate the brightest thing in
// the dark tunnel, so the centroid of a bright blob of plate-like size gives
// the bearing of the plate's centre, without its pose.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "components/gimbal_tracker/mono_image.h"

namespace flisp::tracker {

struct BlobDetectorParams {
  double threshold = 70.0;     ///< grey level above which a pixel is bright
  double min_area_px = 6.0;    ///< filled area of an acceptable blob
  double max_area_px = 40000.0;
};

struct Blob {
  Eigen::Vector2d centroid_px;  ///< of the filled outline (holes of dark cells included)
  double area_px = 0.0;
};

/// Where the tracker expects the plate, and how far from there a blob may be.
struct BlobHint {
  Eigen::Vector2d centre_px;
  double radius_px = 0.0;
  double area_px = 0.0;  ///< expected filled area
};

/// With a hint: the acceptable blob nearest to its centre within its radius,
/// whose area is within a factor 4 of the expected one. Without: the largest
/// acceptable blob. None when there is none.
std::optional<Blob> detect_bright_blob(const MonoImageView& image, const BlobDetectorParams& params,
                                       const std::optional<BlobHint>& hint);

}  // namespace flisp::tracker
