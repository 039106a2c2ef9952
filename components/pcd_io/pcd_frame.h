// PCD files into one LiDAR frame of float x, y, z for the planner, read with
// PCL's own reader (pcl::PCDReader into pcl::PCLPointCloud2), so any field
// layout works: DATA ascii, binary or binary_compressed; organized (HEIGHT > 1)
// or not; other fields (intensity, ring, t, reflectivity, ...) ignored; x, y, z
// as F4 or F8 (converted to float). The file is checked first (pcd_header.h,
// pcd_data_check.h), so a truncated, lying or hostile file is a PcdError naming
// the file, the line or byte and the problem, never a crash or a huge allocation.
//
//   const flisp::pcd::PcdFrame frame = flisp::pcd::load_pcd_file("scan.pcd");  // throws PcdError
//   const flisp::ugv::UgvPlan plan = flisp::ugv::plan(frame.view(), imu, params);
//
// A file of 0 points is valid: it loads as an empty frame, and the planner says
// the cloud is empty (status invalid_input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "components/pcd_io/pcd_error.h"
#include "components/pcd_io/pcd_header.h"
#include "components/ugv_planner/cloud_view.h"

namespace flisp::pcd {

/// One loaded PCD cloud, owning its points.
struct PcdFrame {
  PcdHeader header;        ///< what the file declared: fields, encoding, VIEWPOINT
  std::size_t rows = 0;    ///< HEIGHT
  std::size_t cols = 0;    ///< WIDTH
  bool organized = false;  ///< HEIGHT > 1: rows are beams, columns azimuth steps
  /// x, y, z of each point in row-major order (3 floats a point), NaN kept.
  std::vector<float> xyz;
  /// One value a point when the file has an "intensity" field (any numeric type,
  /// converted to float), else empty.
  std::vector<float> intensity;

  std::size_t size() const { return rows * cols; }
  bool empty() const { return size() == 0; }
  /// True when x, y and z were float64 in the file.
  bool xyz_was_double() const;
  /// Number of points whose x, y and z are all finite.
  std::size_t finite_points() const;
  /// A view of xyz for the planner; valid while this frame lives and is not changed.
  ugv::CloudView view() const;
};

/// Reads and checks a PCD file. Throws PcdError: the path does not exist, is a
/// directory or not a regular file, cannot be read, or is not a valid PCD file.
PcdFrame load_pcd_file(const std::string& path, const PcdLimits& limits = {});

/// The same for a PCD file's bytes in memory; `name` stands for the file in errors.
PcdFrame load_pcd_buffer(const void* data, std::size_t size, const std::string& name,
                         const PcdLimits& limits = {});

}  // namespace flisp::pcd
