#include "tests/gimbal_tracker/tracker_sim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "components/sim_gimbal/camera_renderer.h"
#include "components/sim_gimbal/gimbal_model.h"
#include "components/sim_gimbal/livox_scan.h"
#include "components/sim_gimbal/rig_geometry.h"
#include "components/sim_raycast/ray_caster.h"
#include "components/sim_world/world.h"
#include "components/sim_world/world_mesh.h"

namespace flisp::tracker::test {
namespace {

sim::TriangleMesh tunnel_mesh() {
  sim::World w;
  w.name = "tracker_test";
  w.section.diameter_m = 8.0;
  sim::Segment s;
  s.length_m = 120.0;
  w.segments = {s};
  return sim::build_world_mesh(w);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

struct TrackerSim::Impl {
  GimbalTrackerParams params;
  sim::RayCaster caster{tunnel_mesh()};
  sim::RigGeometry rig;
  sim::RenderParams render;
  sim::LivoxParams livox;
  explicit Impl(const GimbalTrackerParams& p) : params(p) {}
};

TrackerSim::TrackerSim(const GimbalTrackerParams& params) : impl_(std::make_unique<Impl>(params)) {}
TrackerSim::~TrackerSim() = default;

std::vector<SimSample> TrackerSim::run(const SimScenario& sc) {
  image_seconds_.clear();
  scan_seconds_.clear();
  GimbalTracker tracker(impl_->params);
  sim::GimbalModel gimbal{sim::GimbalParams{}};
  sim::CameraRenderer renderer(impl_->render);
  sim::LivoxScanner scanner(impl_->livox);

  auto ugv_yaw = [&](double t) { return sc.ugv_yaw_amplitude_rad * std::sin(0.4 * t); };
  auto ugv_pose = [&](double t) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translate(Eigen::Vector3d(5.0 + sc.ugv_speed_mps * t, 0.0, 0.0));
    p.rotate(Eigen::AngleAxisd(ugv_yaw(t), Eigen::Vector3d::UnitZ()));
    return p;
  };
  auto uav_pose = [&](double t) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translate(Eigen::Vector3d(5.0 + sc.ugv_speed_mps * t + sc.uav_ahead_m,
                                sc.lateral_amplitude_m * std::sin(0.5 * t),
                                sc.uav_height_m + 0.2 * std::sin(0.3 * t)));
    p.rotate(Eigen::AngleAxisd(0.1 * std::sin(0.2 * t), Eigen::Vector3d::UnitZ()));
    return p;
  };

  std::vector<SimSample> samples;
  uint64_t image_index = 0;
  uint64_t scan_index = 0;
  Measurement image_result = Measurement::kNone;
  Measurement scan_result = Measurement::kNone;
  const int ticks = static_cast<int>(std::lround(sc.duration_s * 100.0));
  for (int tick = 1; tick <= ticks; ++tick) {
    const double t = tick * 0.01;
    gimbal.step(0.01, t);
    const bool visible = sc.visible(t);
    const sim::RigPoses rig = sim::rig_poses(impl_->rig, ugv_pose(t), gimbal.pan(), gimbal.tilt());
    tracker.set_ugv_yaw_rate(sc.ugv_yaw_amplitude_rad * 0.4 * std::cos(0.4 * t));
    const int phase = tick % 10;
    if (phase == 0 || phase == 3 || phase == 7) {  // 30 images a second
      const std::optional<Eigen::Isometry3d> uav =
          visible ? std::optional<Eigen::Isometry3d>(uav_pose(t)) : std::nullopt;
      const sim::MonoImage image = renderer.render(rig.world_from_camera_optical, uav, image_index++);
      const auto start = std::chrono::steady_clock::now();
      image_result = tracker.add_image(t, {image.width, image.height, image.width, image.data.data()}, gimbal.pan(),
                        gimbal.tilt());
      image_seconds_.push_back(seconds_since(start));
    }
    if (phase == 0) {  // 10 scans a second
      sim::DynamicScene scene;
      if (visible) {
        sim::OrientedBox box;
        box.centre = uav_pose(t).translation();
        box.rotation = uav_pose(t).linear();
        box.half_extents = impl_->render.uav.half_extents;
        scene.vehicles.push_back(box);
      }
      const std::vector<sim::LivoxPoint> points =
          scanner.scan(scan_index++, rig.world_from_livox, impl_->caster, scene);
      std::vector<Eigen::Vector3f> xyz;
      xyz.reserve(points.size());
      for (const sim::LivoxPoint& p : points) xyz.push_back(p.position);
      const auto start = std::chrono::steady_clock::now();
      scan_result = tracker.add_scan(t, xyz, gimbal.pan(), gimbal.tilt());
      scan_seconds_.push_back(seconds_since(start));
    }
    if (tick % 2 == 0) {  // 50 Hz outputs and commands
      SimSample s;
      s.t_s = t;
      s.estimate = tracker.update(t);
      const Eigen::Isometry3d relative = ugv_pose(t).inverse() * uav_pose(t);
      s.truth = relative.translation();
      s.truth_yaw_rad = std::atan2(relative.linear()(1, 0), relative.linear()(0, 0));
      s.visible = visible;
      s.image_result = image_result;
      s.scan_result = scan_result;
      const Eigen::Vector3d in_camera = rig.world_from_camera_optical.inverse() * uav_pose(t).translation();
      s.off_axis_rad = std::atan2(in_camera.head<2>().norm(), in_camera.z());
      samples.push_back(s);
      const GimbalRates rates = tracker.gimbal_command(t, gimbal.pan(), gimbal.tilt(), 0.02);
      gimbal.command(rates.pan_rate, rates.tilt_rate, t);
    }
  }
  return samples;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t i = std::min(values.size() - 1,
                                 static_cast<std::size_t>(std::ceil(q * values.size())) - (q > 0 ? 1 : 0));
  return values[i];
}

}  // namespace flisp::tracker::test
