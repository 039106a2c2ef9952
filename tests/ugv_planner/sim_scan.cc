#include "tests/ugv_planner/sim_scan.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_model.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"
#include "components/sim_world/world_queries.h"

namespace flisp::ugv::test {

namespace {

constexpr double kGravityMps2 = 9.81;

// sim/os1_lidar's defaults: mounted 0.3 m forward, 1.1 m up on sim/ugv's 1.2 x 0.8 x
// 1.0 m body, 0.1 % dropouts, range noise 1.5-3 cm.
sim::Os1Config sensor_config() {
  sim::Os1Config config;
  config.mount.translation() = Eigen::Vector3d(0.3, 0.0, 1.1);
  config.body_centre = Eigen::Vector3d(0.0, 0.0, 0.5);
  config.body_half_extents = Eigen::Vector3d(0.6, 0.4, 0.5);
  config.dropout_probability = 0.001;
  return config;
}

std::string source_path(const std::string& relative) {
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  return std::string(source != nullptr ? source : ".") + "/" + relative;
}

}  // namespace

struct SimWorldScanner::State {
  explicit State(const std::string& path)
      : world(sim::load_world_file(path)), caster(sim::build_world_mesh(world)), queries(world) {}
  sim::World world;
  sim::RayCaster caster;
  sim::WorldQueries queries;
  sim::Os1Model model{sensor_config()};
};

SimWorldScanner::SimWorldScanner(const std::string& world_file)
    : state_(std::make_unique<State>(source_path(world_file))) {}
SimWorldScanner::~SimWorldScanner() = default;

CloudView SimScan::view() const {
  const auto layout = cloud::XyzLayout::of(cloud);
  return CloudView::interleaved(cloud.data().data(), layout.point_step, cloud.row_step(),
                                layout.offsets[0], layout.offsets[1], layout.offsets[2],
                                cloud.height(), cloud.width(), cloud.height() > 1);
}

SimScan SimWorldScanner::scan(const SimPose& pose) const {
  const sim::WorldQueries& q = state_->queries;
  sim::VehicleMotion vehicle;
  Eigen::Vector3d base = q.point_at(pose.station_m, pose.lateral_m, 0.0);
  base.z() = q.floor_under(base).height_m;
  const Eigen::Vector3d tangent = q.centreline_tangent(pose.station_m);
  // Standing on the circular invert: rolled by asin(lateral / R).
  const double radius = 0.5 * state_->world.section.diameter_m;
  const double roll = std::asin(std::clamp(pose.lateral_m / radius, -1.0, 1.0));
  vehicle.pose.translation() = base;
  vehicle.pose.linear() =
      (Eigen::AngleAxisd(std::atan2(tangent.y(), tangent.x()) + pose.heading_rad,
                         Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  sim::DynamicScene scene;
  scene.people = sim::people_at(state_->world, pose.time_s);
  const sim::Os1Model& model = state_->model;
  const sim::Os1Scan scan = model.scan(state_->caster, scene, vehicle, 0, 1);
  SimScan out;
  out.cloud = sim::to_point_cloud(
      scan, model.config().beams.destagger_shifts(model.config().columns), "os_lidar");
  out.world_from_lidar = vehicle.pose * model.config().mount;
  out.specific_force_mps2 =
      out.world_from_lidar.linear().transpose() * Eigen::Vector3d(0.0, 0.0, kGravityMps2);
  return out;
}

double SimWorldScanner::lateral_of(const Eigen::Vector3d& world) const {
  return state_->queries.locate(world).lateral_m;
}
double SimWorldScanner::station_of(const Eigen::Vector3d& world) const {
  return state_->queries.locate(world).station_m;
}
double SimWorldScanner::end_station_m() const { return state_->world.end_station_m(); }

double SimWorldScanner::gate_station_m(const std::string& name) const {
  for (const sim::Gate& gate : state_->world.gates) {
    if (gate.name == name) return gate.station_m;
  }
  throw std::runtime_error("the world has no gate '" + name + "'");
}

}  // namespace flisp::ugv::test
