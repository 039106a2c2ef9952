#include "components/gimbal_tracker/lidar_range.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <functional>
#include <limits>

namespace flisp::tracker {
namespace {

struct Cluster {
  Eigen::Vector3d centroid;
  int points;
  double extent_m;
};

bool isolated(const LidarScan& scan, const LidarRangeParams& params, const Cluster& c);

// No more than max_neighbours points of the whole scan lie between the
// cluster's extent and isolation_m beyond it.
bool isolated(const LidarScan& scan, const LidarRangeParams& params, const Cluster& c) {
  const Eigen::Vector3f centre = c.centroid.cast<float>();
  const float inner = static_cast<float>(c.extent_m + 0.5 * params.cluster_tolerance_m);
  const float outer = static_cast<float>(c.extent_m + params.isolation_m);
  int neighbours = 0;
  for (const Eigen::Vector3f& p : scan.points) {
    const float d = (p - centre).norm();
    if (d > inner && d <= outer && ++neighbours > params.max_neighbours) return false;
  }
  return true;
}

// Euclidean clusters of the points `keep` accepts, of UAV-like size.
std::vector<Cluster> uav_clusters(const LidarScan& scan, const LidarRangeParams& params,
                                  const std::function<bool(const Eigen::Vector3f&)>& keep) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const Eigen::Vector3f& p : scan.points) {
    if (p.allFinite() && keep(p)) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  std::vector<Cluster> clusters;
  if (static_cast<int>(cloud->size()) < params.min_points) return clusters;
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> indices;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(params.cluster_tolerance_m);
  extraction.setMinClusterSize(params.min_points);
  extraction.setMaxClusterSize(std::numeric_limits<int>::max());
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(cloud);
  extraction.extract(indices);
  for (const pcl::PointIndices& members : indices) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : members.indices) sum += (*cloud)[i].getVector3fMap().cast<double>();
    Cluster c{sum / static_cast<double>(members.indices.size()),
              static_cast<int>(members.indices.size()), 0.0};
    for (int i : members.indices) {
      c.extent_m = std::max(c.extent_m, ((*cloud)[i].getVector3fMap().cast<double>() - c.centroid).norm());
    }
    if (c.extent_m <= params.max_extent_m && isolated(scan, params, c)) clusters.push_back(c);
  }
  return clusters;
}

LidarFix fix_of(const Cluster& c, const LidarScan& scan, const LidarRangeParams& params) {
  const Eigen::Vector3d los = (c.centroid - scan.origin).normalized();
  return {c.centroid + params.centre_depth_m * los, c.centroid, c.points, c.extent_m};
}

}  // namespace

std::optional<LidarFix> find_uav_near(const LidarScan& scan, const LidarRangeParams& params,
                                      const Eigen::Vector3d& predicted, double radius_m) {
  const Eigen::Vector3f centre = predicted.cast<float>();
  const float r2 = static_cast<float>(radius_m * radius_m);
  const std::vector<Cluster> clusters =
      uav_clusters(scan, params, [&](const Eigen::Vector3f& p) { return (p - centre).squaredNorm() <= r2; });
  const Cluster* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Cluster& c : clusters) {
    const double d = (fix_of(c, scan, params).position - predicted).norm();
    if (d < best_distance) {
      best_distance = d;
      best = &c;
    }
  }
  if (!best) return std::nullopt;
  return fix_of(*best, scan, params);
}

std::optional<LidarFix> find_uav_along(const LidarScan& scan, const LidarRangeParams& params,
                                       const Eigen::Vector3d& ray_origin,
                                       const Eigen::Vector3d& direction, double radius_m,
                                       double min_range_m, double max_range_m) {
  const Eigen::Vector3f o = ray_origin.cast<float>();
  const Eigen::Vector3f d = direction.normalized().cast<float>();
  const std::vector<Cluster> clusters = uav_clusters(scan, params, [&](const Eigen::Vector3f& p) {
    const float along = (p - o).dot(d);
    return along >= min_range_m && along <= max_range_m &&
           (p - o - along * d).norm() <= static_cast<float>(radius_m);
  });
  const Cluster* best = nullptr;
  double best_range = std::numeric_limits<double>::infinity();
  for (const Cluster& c : clusters) {
    const double range = (c.centroid - ray_origin).dot(direction.normalized());
    if (range < best_range) {
      best_range = range;
      best = &c;
    }
  }
  if (!best) return std::nullopt;
  return fix_of(*best, scan, params);
}

}  // namespace flisp::tracker
