#include "tests/uav_planner/sim_frames.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <Eigen/Geometry>

#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/sim_lidar/os1_cloud.h"
#include "components/sim_lidar/os1_model.h"
#include "components/sim_world/world_actors.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_mesh.h"
#include "components/sim_world/world_queries.h"

namespace flisp::uav::test {

namespace {

sim::Os1Config sensor_config(unsigned seed) {
  sim::Os1Config config;  // the component's defaults: noise, ranges
  config.mount.translation() = Eigen::Vector3d(0.3, 0.0, 1.1);
  config.body_centre = Eigen::Vector3d(0.0, 0.0, 0.5);
  config.body_half_extents = Eigen::Vector3d(0.6, 0.4, 0.5);
  config.seed = seed;
  return config;
}

}  // namespace

struct SimWorld::State {
  explicit State(const std::string& path)
      : world(sim::load_world_file(path)), caster(sim::build_world_mesh(world)), queries(world) {}
  sim::World world;
  sim::RayCaster caster;
  sim::WorldQueries queries;
};

std::string source_path(const std::string& relative) {
  if (!relative.empty() && relative[0] == '/') return relative;
  const char* source = std::getenv("FLISP_SOURCE_DIR");
  return std::string(source != nullptr ? source : ".") + "/" + relative;
}

SimWorld::SimWorld(const std::string& world_file)
    : state_(std::make_unique<State>(source_path(world_file))) {}
SimWorld::~SimWorld() = default;
SimWorld::SimWorld(SimWorld&&) noexcept = default;

double SimWorld::start_station_m() const { return state_->world.ugv_start.station_m; }
double SimWorld::start_heading_rad() const { return state_->world.ugv_start.heading_rad; }
double SimWorld::end_station_m() const { return state_->world.end_station_m(); }

ugv::CloudView SimWorld::Frame::view() const {
  const auto layout = cloud::XyzLayout::of(cloud);
  return ugv::CloudView::interleaved(cloud.data().data(), layout.point_step, cloud.row_step(),
                                     layout.offsets[0], layout.offsets[1], layout.offsets[2],
                                     cloud.height(), cloud.width(), cloud.height() > 1);
}

SimWorld::Frame SimWorld::scan(double station_m, double heading_rad, unsigned seed) const {
  const sim::Os1Config config = sensor_config(seed);
  const sim::Os1Model model(config);
  sim::VehicleMotion vehicle;
  const Eigen::Vector3d tangent = state_->queries.centreline_tangent(station_m);
  vehicle.pose.translation() = state_->queries.centreline_point(station_m);
  vehicle.pose.linear() =
      Eigen::AngleAxisd(std::atan2(tangent.y(), tangent.x()) + heading_rad, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  sim::DynamicScene scene;
  scene.people = sim::people_at(state_->world, 0.0);
  const sim::Os1Scan scan = model.scan(state_->caster, scene, vehicle, 0, seed);
  Frame frame;
  frame.cloud = sim::to_point_cloud(scan, config.beams.destagger_shifts(config.columns), "os_lidar");
  frame.world_from_lidar = vehicle.pose * config.mount;
  frame.floor_z_in_lidar_m = -config.mount.translation().z();
  frame.ugv = ugv::plan(frame.view(), Eigen::Vector3d(0.0, 0.0, 9.81), ugv::UgvPlannerParams{});
  return frame;
}

}  // namespace flisp::uav::test
