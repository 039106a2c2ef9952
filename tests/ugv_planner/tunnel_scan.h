// A small analytic ray caster for the UGV planner's tests: OS1-64-like organized
// scans of a circular tunnel, straight or turning on an arc, with a floor, people
// and holes, from a LiDAR at a known pose. Every scan is deterministic for a seed.
//
// World frame: x along the tunnel's straight part, y left, z up; the tunnel axis
// runs along y = 0, z = 0 up to curve_start_x_m and then (if curve_radius_m > 0)
// on a horizontal arc of that radius, to the left or to the right. The circular
// invert is at z = -radius_m; an optional flat floor lies flat_floor_height_m
// above it. The LiDAR stands at x = 0, lateral_offset_m from the axis,
// sensor_height_m above the floor below it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "components/ugv_planner/cloud_view.h"

namespace flisp::ugv::test {

/// A person: a vertical cylinder standing on the floor at (x_m, y_m).
struct Person {
  double x_m = 10.0;
  double y_m = 0.0;
  double radius_m = 0.25;
  double height_m = 1.8;
};

/// A region of the floor that returns nothing (water reflection), x/y in world metres.
struct FloorHole {
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
};

/// A sluice gate: a wall across the straight part of the tunnel, x_m ahead in world
/// x, thickness_m thick, with a rectangular opening centred on the axis,
/// opening_width_m wide and opening_height_m high above the floor at the axis (a
/// zero width closes the tunnel).
struct Gate {
  double x_m = 20.0;
  double thickness_m = 0.4;
  double opening_width_m = 4.0;
  double opening_height_m = 3.5;
};

struct TunnelScanSpec {
  // Tunnel.
  double radius_m = 6.5;
  double flat_floor_height_m = 0.0;  ///< flat floor above the invert; 0: circular floor
  double curve_start_x_m = 0.0;
  double curve_radius_m = 0.0;  ///< 0: straight
  bool curve_left = true;
  std::vector<Person> people;
  std::vector<FloorHole> holes;
  std::vector<Gate> gates;
  // LiDAR pose.
  double lateral_offset_m = 0.0;  ///< + left of the axis
  double sensor_height_m = 1.2;   ///< above the floor below it
  double roll_rad = 0.0;          ///< world_from_lidar = Rz(yaw) Ry(pitch) Rx(roll)
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;  ///< + turned left of the tunnel
  // LiDAR model (Ouster OS1-64 gen 1).
  std::size_t rows = 64;
  std::size_t cols = 1024;
  double vertical_fov_deg = 33.2;  ///< beams evenly over +-16.6 deg
  double min_range_m = 0.8;
  double max_range_m = 120.0;
  double blind_range_m = 0.0;  ///< near-field blind spot: returns closer than this are lost
  double range_noise_m = 0.0;  ///< Gaussian, along the beam
  double dropout_probability = 0.0;
  std::uint32_t seed = 1;
};

/// An organized scan: rows x cols points of 4 floats (x, y, z, intensity), 16 bytes
/// each like flisp::msg::PointCloud from an Ouster driver; NaN where no return.
struct TunnelScan {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<float> xyzi;
  Eigen::Isometry3d world_from_lidar = Eigen::Isometry3d::Identity();

  CloudView view() const;
  /// The accelerometer's specific force at rest in the LiDAR frame (m/s^2).
  Eigen::Vector3d specific_force_mps2() const;
  /// Number of points with a return.
  std::size_t returns() const;
};

TunnelScan make_tunnel_scan(const TunnelScanSpec& spec);

/// The same points with the no-returns dropped, shuffled (seeded), as one row.
TunnelScan unorganized(const TunnelScan& scan, std::uint32_t seed);

/// Signed horizontal distance of a world point from the tunnel axis, + left.
double lateral_offset_from_axis_m(const TunnelScanSpec& spec, const Eigen::Vector3d& world);

/// World z of the floor at a lateral offset from the axis.
double floor_height_m(const TunnelScanSpec& spec, double lateral_from_axis_m);

}  // namespace flisp::ugv::test
