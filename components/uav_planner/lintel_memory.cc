#include "components/uav_planner/lintel_memory.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <utility>

#include "components/ugv_planner/param_check.h"

namespace flisp::uav {

namespace {

// Voxel indices per axis, offset into 21 bits each of a 64-bit key: +-2^20
// voxels around the odometry origin (+-210 km at 0.2 m, +-10 km at the smallest
// voxel); a point beyond is not kept.
constexpr std::int64_t kAxisOffset = std::int64_t{1} << 20;
constexpr std::int64_t kAxisSpan = std::int64_t{1} << 21;

std::optional<std::uint64_t> voxel_key(const Eigen::Vector3d& p, double voxel_m) {
  std::uint64_t key = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double cell = std::floor(p[axis] / voxel_m);
    if (!(cell >= -kAxisOffset && cell < kAxisOffset)) return std::nullopt;  // also NaN
    key = key * kAxisSpan + static_cast<std::uint64_t>(static_cast<std::int64_t>(cell) + kAxisOffset);
  }
  return key;
}

}  // namespace

std::string LintelMemoryParams::validate() const {
  ugv::ParamCheck c("lintel_memory");
  c.range("voxel_m", voxel_m, 0.01, 1.0, "m");
  c.range("forget_behind_m", forget_behind_m, 0.0, 100.0, "m");
  c.range("max_age_s", max_age_s, 0.0, 3600.0, "s", ugv::ParamCheck::open_low);
  c.count("max_points", max_points, 1, 1000000);
  return c.message();
}

LintelMemory::LintelMemory(const LintelMemoryParams& params) : params_(params) {
  if (const std::string bad = params_.validate(); !bad.empty()) throw std::invalid_argument(bad);
}

const std::vector<Eigen::Vector3f>& LintelMemory::recall(const Eigen::Isometry3d& odom_from_lidar,
                                                          double time_s) {
  const Eigen::Vector3d origin = odom_from_lidar.translation();
  // Behind is against the LiDAR's forward axis, level in the odometry frame (z
  // up), so that a pitched vehicle on a ramp does not shorten the reach.
  Eigen::Vector3d forward = odom_from_lidar.linear().col(0);
  if (const Eigen::Vector3d level(forward.x(), forward.y(), 0.0); level.norm() > 1e-6) {
    forward = level.normalized();
  }
  for (auto it = voxels_.begin(); it != voxels_.end();) {
    const Kept& kept = it->second;
    const bool too_old = std::abs(time_s - kept.time_s) > params_.max_age_s;
    const bool behind = -(kept.odom - origin).dot(forward) > params_.forget_behind_m;
    it = too_old || behind ? voxels_.erase(it) : std::next(it);
  }
  const Eigen::Isometry3d lidar_from_odom = odom_from_lidar.inverse();
  recalled_.clear();
  for (const auto& [key, kept] : voxels_) {
    recalled_.push_back((lidar_from_odom * kept.odom).cast<float>());
  }
  return recalled_;
}

void LintelMemory::remember(const std::vector<Eigen::Vector3f>& lidar_points,
                            const Eigen::Isometry3d& odom_from_lidar, double time_s) {
  for (const Eigen::Vector3f& point : lidar_points) {
    if (!point.allFinite()) continue;
    const Eigen::Vector3d odom = odom_from_lidar * point.cast<double>();
    const std::optional<std::uint64_t> key = voxel_key(odom, params_.voxel_m);
    if (!key) continue;
    const auto [it, added] = voxels_.try_emplace(*key, Kept{odom, time_s});
    if (added) continue;
    Kept& kept = it->second;
    if (odom.z() < kept.odom.z()) kept.odom = odom;
    kept.time_s = std::max(kept.time_s, time_s);
  }
  forget_oldest_beyond_bound();
}

void LintelMemory::forget_oldest_beyond_bound() {
  if (voxels_.size() <= params_.max_points) return;
  std::vector<std::pair<double, std::uint64_t>> by_time;
  by_time.reserve(voxels_.size());
  for (const auto& [key, kept] : voxels_) by_time.emplace_back(kept.time_s, key);
  const std::size_t excess = voxels_.size() - params_.max_points;
  std::nth_element(by_time.begin(), by_time.begin() + static_cast<std::ptrdiff_t>(excess - 1),
                   by_time.end());
  for (std::size_t k = 0; k < excess; ++k) voxels_.erase(by_time[k].second);
}

}  // namespace flisp::uav
