#include "components/ouster_os1/os1_cloud.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "components/point_cloud_utils/ouster_point_layout.h"
#include "core/clock.h"

namespace flisp::ouster {

CloudProjector::CloudProjector(const BeamIntrinsics& intrinsics, int columns) : columns_(columns) {
  const std::string problem = intrinsics.problem();
  if (!problem.empty()) throw std::invalid_argument("beam intrinsics: " + problem);
  if (columns != 512 && columns != 1024 && columns != 2048) {
    throw std::invalid_argument("columns " + std::to_string(columns) +
                                " is not one of 512, 1024, 2048");
  }
  const std::vector<int> shifts = intrinsics.destagger_shifts(columns);
  const double n_m = intrinsics.lidar_origin_to_beam_origin_mm * 1e-3;
  pixels_.resize(intrinsics.beams() * static_cast<std::size_t>(columns));
  for (std::size_t b = 0; b < intrinsics.beams(); ++b) {
    const double phi = intrinsics.altitudes_deg[b] * M_PI / 180.0;
    const double theta_a = -intrinsics.azimuth_offsets_deg[b] * M_PI / 180.0;
    for (int c = 0; c < columns; ++c) {
      Pixel& p = pixels_[b * static_cast<std::size_t>(columns) + static_cast<std::size_t>(c)];
      p.measurement = (c + shifts[b]) % columns;
      const double theta_e = 2.0 * M_PI * (1.0 - static_cast<double>(p.measurement) / columns);
      p.direction[0] = std::cos(theta_e + theta_a) * std::cos(phi);
      p.direction[1] = std::sin(theta_e + theta_a) * std::cos(phi);
      p.direction[2] = std::sin(phi);
      // (r - n) d + n (cos theta_e, sin theta_e, 0) = r d + n ((cos, sin, 0) - d)
      p.origin[0] = n_m * (std::cos(theta_e) - p.direction[0]);
      p.origin[1] = n_m * (std::sin(theta_e) - p.direction[1]);
      p.origin[2] = -n_m * p.direction[2];
    }
  }
}

msg::PointCloud CloudProjector::project(const LidarScan& scan, const std::string& frame_id) const {
  if (scan.columns != columns_) {
    throw std::invalid_argument("a scan of " + std::to_string(scan.columns) +
                                " columns given to the projector of " + std::to_string(columns_));
  }
  const int beams = kPixelsPerColumn;
  msg::PointCloud cloud = cloud::make_ouster_cloud(static_cast<uint32_t>(beams),
                                                   static_cast<uint32_t>(columns_));
  cloud.header().stamp(core::to_msg_time(static_cast<core::TimeNs>(scan.start_ns())));
  cloud.header().frame_id(frame_id);
  const std::vector<uint32_t> offsets = scan.column_offsets_ns();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  bool dense = true;
  for (int b = 0; b < beams; ++b) {
    for (int c = 0; c < columns_; ++c) {
      const std::size_t i = static_cast<std::size_t>(b) * columns_ + static_cast<std::size_t>(c);
      const Pixel& p = pixels_[i];
      const LidarPixel& pixel = scan.at(b, p.measurement);
      cloud::OusterPoint point;
      // Pixels of missing or invalid columns were left zero by the assembler.
      if (pixel.range_mm == 0) {
        dense = false;
        point.x = point.y = point.z = nan;
      } else {
        const double r_m = pixel.range_mm * 1e-3;
        point.x = static_cast<float>(p.origin[0] + r_m * p.direction[0]);
        point.y = static_cast<float>(p.origin[1] + r_m * p.direction[1]);
        point.z = static_cast<float>(p.origin[2] + r_m * p.direction[2]);
      }
      point.intensity = static_cast<float>(pixel.signal);
      point.t_ns = offsets[static_cast<std::size_t>(p.measurement)];
      point.reflectivity = pixel.reflectivity;
      point.ring = static_cast<uint16_t>(b);
      point.ambient = pixel.near_ir;
      point.range_mm = pixel.range_mm;
      cloud::set_ouster_point(cloud, i, point);
    }
  }
  cloud.is_dense(dense);
  return cloud;
}

}  // namespace flisp::ouster
