#include "tests/bench/compare_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_model.h"
#include "components/sim_world/section_profile.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"
#include "components/sim_world/world_queries.h"

namespace flisp::bench {

namespace {

// The UGV's sensor as in the mission (config/missions/tunnel.yaml) and the UAV
// planner's sim frames: the OS1-64 1.1 m up, 0.3 m ahead of the base.
sim::Os1Config sensor_config(unsigned seed) {
  sim::Os1Config config;
  config.mount.translation() = Eigen::Vector3d(0.3, 0.0, 1.1);
  config.body_centre = Eigen::Vector3d(0.0, 0.0, 0.5);
  config.body_half_extents = Eigen::Vector3d(0.6, 0.4, 0.5);
  config.seed = seed;
  return config;
}

sim::World load(const std::string& path) {
  try {
    return sim::load_world_file(path);
  } catch (const std::exception& error) {
    throw std::runtime_error("world file " + path + ": " + error.what());
  }
}

// Plan-view distance from (s, l) to a gate's solid part: the faces along the
// tunnel, the opening's sides across it (its height is above the UGV's 1 m).
double gate_distance(const sim::Gate& gate, double s, double l) {
  const double along = std::max({0.0, gate.station_m - s, s - (gate.station_m + gate.thickness_m)});
  const double across = 0.5 * gate.opening_width_m - std::abs(l - gate.opening_lateral_m);
  if (across <= 0.0) return along;  // in line with the solid part: its face
  return along > 0.0 ? std::hypot(along, across) : across;
}

}  // namespace

struct CompareWorld::State {
  explicit State(const std::string& path)
      : world(load(path)), caster(sim::build_world_mesh(world)), queries(world), profile(world.section) {}
  sim::World world;
  sim::RayCaster caster;
  sim::WorldQueries queries;
  sim::SectionProfile profile;
};

CompareWorld::CompareWorld(const std::string& world_file) : state_(std::make_unique<State>(world_file)) {}
CompareWorld::~CompareWorld() = default;
CompareWorld::CompareWorld(CompareWorld&&) noexcept = default;

double CompareWorld::end_station_m() const { return state_->world.end_station_m(); }
const std::string& CompareWorld::name() const { return state_->world.name; }

ugv::CloudView SimFrame::view() const {
  const auto layout = cloud::XyzLayout::of(cloud);
  return ugv::CloudView::interleaved(cloud.data().data(), layout.point_step, cloud.row_step(),
                                     layout.offsets[0], layout.offsets[1], layout.offsets[2],
                                     cloud.height(), cloud.width(), cloud.height() > 1);
}

SimFrame CompareWorld::scan(const FramePose& pose) const {
  const sim::Os1Config config = sensor_config(pose.seed);
  const sim::Os1Model model(config);
  sim::VehicleMotion vehicle;
  const Eigen::Vector3d tangent = state_->queries.centreline_tangent(pose.station_m);
  vehicle.pose.translation() = state_->queries.point_at(pose.station_m, pose.lateral_m, 0.0);
  vehicle.pose.linear() = Eigen::AngleAxisd(std::atan2(tangent.y(), tangent.x()) + pose.heading_rad,
                                            Eigen::Vector3d::UnitZ())
                              .toRotationMatrix();
  sim::DynamicScene scene;
  scene.people = sim::people_at(state_->world, pose.time_s);
  const sim::Os1Scan scan = model.scan(state_->caster, scene, vehicle, 0, pose.seed);
  SimFrame frame;
  frame.cloud = sim::to_point_cloud(scan, config.beams.destagger_shifts(config.columns), "os_lidar");
  frame.world_from_lidar = vehicle.pose * config.mount;
  frame.time_s = pose.time_s;
  return frame;
}

PathTruth CompareWorld::measure(const std::vector<Eigen::Vector3d>& path_lidar, const SimFrame& frame) const {
  PathTruth truth;
  truth.min_clearance_m = std::numeric_limits<double>::infinity();
  if (path_lidar.empty()) return truth;
  const std::vector<sim::Cylinder> people = sim::people_at(state_->world, frame.time_s);
  const double floor_edge = state_->profile.floor_half_width_m();
  double lateral_sum = 0.0;
  std::size_t samples = 0;
  const auto score = [&](const Eigen::Vector3d& lidar_point) {
    const Eigen::Vector3d p = frame.world_from_lidar * lidar_point;
    const sim::TunnelCoordinates at = state_->queries.locate(p);
    const double lateral = std::abs(at.lateral_m);
    lateral_sum += lateral;
    ++samples;
    truth.lateral_max_m = std::max(truth.lateral_max_m, lateral);
    const auto nearer = [&](double distance, const std::string& what) {
      if (distance < truth.min_clearance_m) {
        truth.min_clearance_m = distance;
        truth.nearest = what;
      }
    };
    nearer(floor_edge - lateral, "wall");
    for (std::size_t i = 0; i < people.size(); ++i) {
      const double d = (p.head<2>() - people[i].base.head<2>()).norm() - people[i].radius_m;
      nearer(d, "person " + state_->world.people[i].name);
    }
    for (const sim::Gate& gate : state_->world.gates) {
      nearer(gate_distance(gate, at.station_m, at.lateral_m), "gate " + gate.name);
    }
  };
  score(path_lidar.front());
  for (std::size_t i = 1; i < path_lidar.size(); ++i) {
    const Eigen::Vector3d& a = path_lidar[i - 1];
    const Eigen::Vector3d& b = path_lidar[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).head<2>().norm() / kTruthStepM)));
    for (int k = 1; k <= steps; ++k) score(a + (b - a) * (static_cast<double>(k) / steps));
  }
  truth.lateral_mean_m = lateral_sum / static_cast<double>(samples);
  truth.min_clearance_m = std::max(0.0, truth.min_clearance_m);
  return truth;
}

CompareWorld::Outline CompareWorld::outline(double from_m, double to_m, double step_m, double time_s) const {
  Outline out;
  const sim::WorldQueries& q = state_->queries;
  const double floor_edge = state_->profile.floor_half_width_m();
  const double wall = state_->profile.half_width_m();
  for (double s = from_m; s <= to_m + 1e-9; s += step_m) {
    out.floor_left.push_back(q.point_at(s, floor_edge, 0.0).head<2>());
    out.floor_right.push_back(q.point_at(s, -floor_edge, 0.0).head<2>());
    out.wall_left.push_back(q.point_at(s, wall, 0.0).head<2>());
    out.wall_right.push_back(q.point_at(s, -wall, 0.0).head<2>());
  }
  for (const sim::Cylinder& person : sim::people_at(state_->world, time_s)) {
    out.people.push_back({person.base.head<2>(), person.radius_m});
  }
  for (const sim::Gate& gate : state_->world.gates) {
    if (gate.station_m + gate.thickness_m < from_m || gate.station_m > to_m) continue;
    const double s0 = gate.station_m, s1 = gate.station_m + gate.thickness_m;
    const double open_left = gate.opening_lateral_m + 0.5 * gate.opening_width_m;
    const double open_right = gate.opening_lateral_m - 0.5 * gate.opening_width_m;
    for (const auto& [inner, outer] : {std::pair{open_left, wall}, std::pair{open_right, -wall}}) {
      out.gates.push_back({q.point_at(s0, inner, 0.0).head<2>(), q.point_at(s1, inner, 0.0).head<2>(),
                           q.point_at(s1, outer, 0.0).head<2>(), q.point_at(s0, outer, 0.0).head<2>()});
    }
  }
  return out;
}

}  // namespace flisp::bench
