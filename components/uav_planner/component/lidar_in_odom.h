// uav/flisp_planner's input 'odometry' for the lintel memory
// (components/uav_planner/lintel_memory.h): where the UGV's LiDAR was in the
// odometry frame at a cloud's stamp, from the UGV odometry (base_link in odom,
// as sim/ugv publishes it) nearest that stamp and the base_link -> LiDAR mount.
// Plain single-threaded logic: the component runs it on its executor.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/input_sync.h"
#include "flisp/msg/geometry.h"

namespace flisp::uav {

/// The LiDAR in the UGV's base_link, R = Rz(yaw) Ry(pitch) Rx(roll); the
/// defaults are the simulated UGV's OS1-64 mount (as uav/trajectory_follower's).
struct LidarMount {
  double x_m = 0.3, y_m = 0.0, z_m = 1.1;
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;

  Eigen::Isometry3d base_from_lidar() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x_m, y_m, z_m);
    t.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return t;
  }
};

class LidarInOdom {
 public:
  using Odometry = std::shared_ptr<const msg::Odometry>;

  /// tolerance_ns: largest |cloud stamp - odometry stamp| used; history: odometry
  /// messages kept (the newest).
  LidarInOdom(const LidarMount& mount, core::TimeNs tolerance_ns, std::size_t history)
      : base_from_lidar_(mount.base_from_lidar()), tolerance_ns_(tolerance_ns),
        history_(std::max<std::size_t>(history, 2)) {}

  /// Kept in stamp order (a late one finds its place); the oldest goes when full.
  void add(const Odometry& odometry) {
    const auto later = std::upper_bound(
        odometries_.begin(), odometries_.end(), core::stamp_of(*odometry),
        [](core::TimeNs stamp, const Odometry& o) { return stamp < core::stamp_of(*o); });
    odometries_.insert(later, odometry);
    if (odometries_.size() > history_) odometries_.pop_front();
  }

  bool empty() const { return odometries_.empty(); }

  enum class Problem {
    none,
    no_odometry,  ///< none has come
    stale,        ///< the nearest is beyond the tolerance
    bad_pose,     ///< the nearest has a non-finite position or no unit quaternion
  };
  struct Placement {
    std::optional<Eigen::Isometry3d> odom_from_lidar;
    Problem kind = Problem::none;
    /// Why there is no placement, e.g. "the UGV odometry nearest the cloud's
    /// stamp is 0.3 s from it (odometry_tolerance_s 0.05)"; "" when there is one.
    std::string problem;
  };

  /// The LiDAR in odom at `stamp`, from the odometry nearest it.
  Placement at(core::TimeNs stamp) const {
    Placement out;
    if (odometries_.empty()) {
      out.kind = Problem::no_odometry;
      out.problem = "no UGV odometry has come on input 'odometry'";
      return out;
    }
    // The first stamped at or after `stamp`, or the one before it when nearer.
    auto nearest_it = std::lower_bound(
        odometries_.begin(), odometries_.end(), stamp,
        [](const Odometry& o, core::TimeNs t) { return core::stamp_of(*o) < t; });
    if (nearest_it == odometries_.end() ||
        (nearest_it != odometries_.begin() &&
         stamp - core::stamp_of(**std::prev(nearest_it)) < core::stamp_of(**nearest_it) - stamp)) {
      --nearest_it;
    }
    const msg::Odometry& nearest = **nearest_it;
    const core::TimeNs gap = std::abs(core::stamp_of(nearest) - stamp);
    if (gap > tolerance_ns_) {
      out.kind = Problem::stale;
      out.problem = "the UGV odometry nearest the cloud's stamp is " + seconds(gap) +
                    " s from it (odometry_tolerance_s " + seconds(tolerance_ns_) + ")";
      return out;
    }
    const auto& p = nearest.pose().position();
    const auto& o = nearest.pose().orientation();
    const Eigen::Quaterniond q(o.w(), o.x(), o.y(), o.z());
    const Eigen::Vector3d position(p.x(), p.y(), p.z());
    if (!position.allFinite() || !q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3) {
      out.kind = Problem::bad_pose;
      out.problem = "the UGV odometry nearest the cloud's stamp has no usable pose";
      return out;
    }
    Eigen::Isometry3d odom_from_base = Eigen::Isometry3d::Identity();
    odom_from_base.translation() = position;
    odom_from_base.linear() = q.normalized().toRotationMatrix();
    out.odom_from_lidar = odom_from_base * base_from_lidar_;
    return out;
  }

 private:
  static std::string seconds(core::TimeNs ns) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", core::ns_to_seconds(ns));
    return text;
  }

  Eigen::Isometry3d base_from_lidar_;
  core::TimeNs tolerance_ns_;
  std::size_t history_;
  std::deque<Odometry> odometries_;
};

}  // namespace flisp::uav
