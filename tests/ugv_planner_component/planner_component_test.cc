// ugv/flisp_planner hosted by the framework in one process (feeder -> planner ->
// sink over the in-process topic bus), fed with synthetic tunnel scans and IMU
// samples. DDS domains 120-125.
#define FLISP_PLANNER_HARNESS_COMPONENTS
#include "tests/ugv_planner_component/planner_harness.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <thread>

#include "core/deployment.h"
#include "core/errors.h"
#include "core/runtime/process.h"

namespace flisp::ugv::test {
namespace {

using namespace std::chrono_literals;

std::string deployment_yaml(int domain_id, const std::string& planner_params) {
  return "name: planner_test\n"
         "domain_id: " + std::to_string(domain_id) + "\n"
         "transport: {interfaces: [127.0.0.1]}\n"
         "processes:\n"
         "  - name: only\n"
         "    components:\n"
         "      - {name: feeder, type: test/planner_feeder, remap: {cloud: lidar/points, imu: imu/data}}\n"
         "      - name: planner\n"
         "        type: ugv/flisp_planner\n"
         "        params: " + planner_params + "\n"
         "        remap: {cloud: lidar/points, imu: imu/data, path: ugv/path,\n"
         "                centreline: ugv/centreline, status: ugv/status}\n"
         "      - {name: sink, type: test/planner_sink,\n"
         "         remap: {path: ugv/path, centreline: ugv/centreline, status: ugv/status}}\n";
}

// The process of deployment_yaml(), started; stopped when it goes out of scope.
class Running {
 public:
  Running(int domain_id, const std::string& planner_params)
      : deployment_(core::parse_deployment(deployment_yaml(domain_id, planner_params),
                                           "planner.yaml")),
        process_(deployment_, "only") {
    harness().reset();
    process_.start();
  }
  ~Running() { process_.stop(); }

 private:
  core::Deployment deployment_;
  core::runtime::Process process_;
};

double yaw_of(const msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

const TunnelScan& straight_scan() {
  static const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  return scan;
}

// The path of straight_scan(): along x on the floor, level headings.
void check_straight_path_geometry(const msg::Path& path);

void check_straight_path(const msg::Path& path, Seconds stamp) {
  INFO("path reason: " << path.reason());
  CHECK(path.status() == msg::PATH_VALID);
  CHECK(path.reason().empty());
  CHECK(core::stamp_of(path) == ns(stamp));
  check_straight_path_geometry(path);
}

void check_straight_path_geometry(const msg::Path& path) {
  CHECK(path.header().frame_id() == "os_lidar");
  REQUIRE(path.poses().size() >= 2);  // collinear points are pruned
  CHECK(path.poses().front().pose().position().x() < 3.0);
  CHECK(path.poses().back().pose().position().x() == Approx(49.5).margin(1.5));
  for (const msg::PoseStamped& pose : path.poses()) {
    CHECK(pose.header().frame_id() == "os_lidar");
    CHECK(core::stamp_of(pose) == core::stamp_of(path));
    CHECK(std::abs(pose.pose().position().y()) < 0.05);
    CHECK(pose.pose().position().z() == Approx(-1.2).margin(0.1));  // the floor under the LiDAR
    CHECK(std::abs(yaw_of(pose.pose().orientation())) < 0.01);
  }
  // Headings point from each pose to the next, level (rotation about z only here).
  for (std::size_t i = 0; i + 1 < path.poses().size(); ++i) {
    const auto& a = path.poses()[i].pose();
    const auto& b = path.poses()[i + 1].pose();
    const double yaw = std::atan2(b.position().y() - a.position().y(),
                                  b.position().x() - a.position().x());
    CHECK(yaw_of(a.orientation()) == Approx(yaw).margin(1e-9));
    CHECK(a.orientation().x() == Approx(0.0).margin(1e-9));
    CHECK(a.orientation().y() == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("a straight tunnel gives a 50 m path along x with the cloud's stamp and frame",
          "[planner_component]") {
  Running running(120, "{}");
  const TunnelScan& scan = straight_scan();
  harness().send(to_cloud(scan, 1000.0));
  harness().send(imu_at(1000.004, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for(1000.0));

  check_straight_path(*harness().path_at(1000.0), 1000.0);

  // The centreline: same header, same frame, one pose per bin on the axis.
  const msg::Path centreline = *harness().centreline_at(1000.0);
  const msg::Path path = *harness().path_at(1000.0);
  CHECK(centreline.status() == msg::PATH_VALID);
  CHECK(centreline.header().frame_id() == path.header().frame_id());
  CHECK(centreline.header().stamp().sec() == path.header().stamp().sec());
  CHECK(centreline.header().stamp().nanosec() == path.header().stamp().nanosec());
  CHECK(centreline.poses().size() == 17);  // not pruned
  for (const msg::PoseStamped& pose : centreline.poses()) {
    CHECK(pose.header().frame_id() == "os_lidar");
    CHECK(std::abs(pose.pose().position().y()) < 0.05);
    CHECK(pose.pose().position().z() == Approx(-1.2).margin(0.1));
  }

  const msg::PlannerStatus status = *harness().status_at(1000.0);
  INFO("status reason: " << status.reason());
  CHECK(status.state() == msg::PLANNER_OK);
  CHECK(status.planner() == "flisp");
  CHECK(status.header().frame_id() == "os_lidar");
  CHECK_THAT(status.reason(), Catch::StartsWith("straight tunnel"));
  CHECK(status.total_duration() > 0.0);
  CHECK(status.total_duration() < 1.0);
  std::vector<std::string> stages;
  double sum = 0.0;
  for (const msg::StageTiming& stage : status.stages()) {
    stages.push_back(stage.stage());
    CHECK(stage.duration() >= 0.0);
    sum += stage.duration();
  }
  CHECK(sum <= status.total_duration() + 1e-6);
  for (const char* stage : {"convert", "input", "attitude", "binning", "curvature_fit",
                            "centreline", "outliers"}) {
    INFO(stage);
    CHECK(std::find(stages.begin(), stages.end(), stage) != stages.end());
  }
  CHECK(std::find(stages.begin(), stages.end(), "total") == stages.end());
}

TEST_CASE("float64, big-endian and padded clouds give the same path as float32",
          "[planner_component]") {
  Running running(121, "{}");
  const TunnelScan& scan = straight_scan();
  const Eigen::Vector3d force = scan.specific_force_mps2();
  harness().send(to_cloud(scan, 1000.0));
  harness().send(imu_at(1000.0, force));
  REQUIRE(harness().wait_for(1000.0));
  const msg::Path reference = *harness().path_at(1000.0);
  REQUIRE(reference.status() == msg::PATH_VALID);

  struct Variant {
    bool float64;
    bool big_endian;
  };
  Seconds stamp = 1001.0;
  for (const Variant v : {Variant{false, false}, Variant{true, false}, Variant{false, true},
                          Variant{true, true}}) {
    INFO("float64 " << v.float64 << ", big-endian " << v.big_endian);
    harness().send(to_cloud_as(scan, stamp, v.float64, v.big_endian));
    harness().send(imu_at(stamp, force));
    REQUIRE(harness().wait_for(stamp));
    const msg::Path path = *harness().path_at(stamp);
    CHECK(harness().status_at(stamp)->state() == msg::PLANNER_OK);
    REQUIRE(path.poses().size() == reference.poses().size());
    for (std::size_t i = 0; i < path.poses().size(); ++i) {
      const auto& p = path.poses()[i].pose().position();
      const auto& r = reference.poses()[i].pose().position();
      CHECK(p.x() == Approx(r.x()).margin(1e-9));
      CHECK(p.y() == Approx(r.y()).margin(1e-9));
      CHECK(p.z() == Approx(r.z()).margin(1e-9));
    }
    stamp += 1.0;
  }
}

TEST_CASE("an IMU sample outside max_skew_s is not paired; the next close one is",
          "[planner_component]") {
  Running running(122, "{max_skew_s: 0.02, stale_input_timeout_s: 30}");
  const TunnelScan& scan = straight_scan();
  // Cloud at 1000.0 with its only IMU sample 50 ms later: no pair, no plan.
  harness().send(to_cloud(scan, 1000.0));
  harness().send(imu_at(1000.05, scan.specific_force_mps2()));
  // Cloud at 1001.0 with a sample 10 ms later: planned.
  harness().send(to_cloud(scan, 1001.0));
  harness().send(imu_at(1001.01, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for(1001.0));
  CHECK(harness().status_at(1001.0)->state() == msg::PLANNER_OK);
  CHECK_FALSE(harness().status_at(1000.0));
  CHECK_FALSE(harness().path_at(1000.0));
}

TEST_CASE("the IMU's mounting rotation lidar_from_imu is applied to its specific force",
          "[planner_component]") {
  TunnelScanSpec spec;
  spec.pitch_rad = 0.03;
  const TunnelScan scan = make_tunnel_scan(spec);
  // The IMU upside down (rolled by pi) and turned by 90 deg in the LiDAR frame.
  const Eigen::Matrix3d lidar_from_imu =
      (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d imu_force = lidar_from_imu.transpose() * scan.specific_force_mps2();
  SECTION("with the rotation configured: planned") {
    Running running(123, "{lidar_from_imu: {roll_rad: 3.141592653589793, yaw_rad: 1.5707963267948966}}");
    harness().send(to_cloud(scan, 1000.0));
    harness().send(imu_at(1000.0, imu_force));
    REQUIRE(harness().wait_for(1000.0));
    const msg::PlannerStatus status = *harness().status_at(1000.0);
    INFO(status.reason());
    CHECK(status.state() == msg::PLANNER_OK);
    for (const auto& pose : harness().path_at(1000.0)->poses()) {
      CHECK(std::abs(pose.pose().position().y()) < 0.05);
    }
  }
  SECTION("without it: the specific force points down, invalid input") {
    Running running(123, "{}");
    harness().send(to_cloud(scan, 1000.0));
    harness().send(imu_at(1000.0, imu_force));
    REQUIRE(harness().wait_for(1000.0));
    const msg::PlannerStatus status = *harness().status_at(1000.0);
    CHECK(status.state() == msg::PLANNER_INVALID_INPUT);
    CHECK_THAT(status.reason(), Catch::StartsWith("imu:"));
    const msg::Path path = *harness().path_at(1000.0);
    CHECK(path.status() == msg::PATH_INVALID);
    CHECK(path.poses().empty());
    CHECK(path.reason() == status.reason());
  }
}

TEST_CASE("no IMU: a stale-input status and an empty invalid path, until pairs resume",
          "[planner_component]") {
  Running running(124, "{stale_input_timeout_s: 0.2, stale_publish_period_s: 0.05}");
  const TunnelScan& scan = straight_scan();
  for (int i = 0; i < 3; ++i) harness().send(to_cloud(scan, 1000.0 + 0.1 * i));
  REQUIRE(flisp::test::wait_until(
      [] {
        auto stale = harness().first_in(msg::PLANNER_STALE_INPUT);
        return stale && harness().sent_all();
      },
      10s));
  // Stale messages keep coming while stale (each check period).
  REQUIRE(flisp::test::wait_until(
      [] {
        std::lock_guard<std::mutex> lock(harness().mutex);
        return harness().statuses.size() >= 3;
      },
      10s));
  {
    const auto [status, path] = *harness().first_in(msg::PLANNER_STALE_INPUT);
    INFO(status.reason());
    CHECK_THAT(status.reason(), Catch::Contains("no cloud paired with an IMU sample"));
    CHECK(status.planner() == "flisp");
    CHECK(path.status() == msg::PATH_INVALID);
    CHECK(path.poses().empty());
    CHECK_FALSE(path.reason().empty());
    std::lock_guard<std::mutex> lock(harness().mutex);
    for (const auto& s : harness().statuses) CHECK(s->state() == msg::PLANNER_STALE_INPUT);
  }
  // The IMU comes back: planning resumes.
  harness().send(to_cloud(scan, 1010.0));
  harness().send(imu_at(1010.0, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for(1010.0));
  CHECK(harness().status_at(1010.0)->state() == msg::PLANNER_OK);
  CHECK(harness().path_at(1010.0)->status() == msg::PATH_VALID);
}

TEST_CASE("the IMU stops: clouds planned DEGRADED on the last gravity estimate, for a while",
          "[planner_component]") {
  Running running(124, "{imu_timeout_s: 0.2, imu_outage_limit_s: 1.0, stale_input_timeout_s: 30}");
  const TunnelScan& scan = straight_scan();
  for (int i = 0; i < 3; ++i) {
    harness().send(to_cloud(scan, 1000.0 + 0.1 * i));
    harness().send(imu_at(1000.0 + 0.1 * i + 0.005, scan.specific_force_mps2()));
  }
  REQUIRE(harness().wait_for(1000.2));
  CHECK(harness().status_at(1000.2)->state() == msg::PLANNER_OK);
  // The IMU's last sample is at 1000.205: 1000.3 is within imu_timeout_s and waits
  // for a sample; 1000.5 and 1001.1 are planned without one; 1001.3 is past the limit.
  // (The IMU must also have been silent for imu_timeout_s of the clock.)
  std::this_thread::sleep_for(300ms);
  harness().send(to_cloud(scan, 1000.3));
  harness().send(to_cloud(scan, 1000.5));
  REQUIRE(harness().wait_for(1000.5));
  const auto degraded = harness().status_at(1000.5);
  INFO(degraded->reason());
  CHECK(degraded->state() == msg::PLANNER_DEGRADED);
  CHECK_THAT(degraded->reason(), Catch::StartsWith("IMU: no sample for 0.295"));
  check_straight_path_geometry(*harness().path_at(1000.5));
  CHECK_FALSE(harness().status_at(1000.3));  // taken with 1000.5, not planned
  harness().send(to_cloud(scan, 1001.1));
  REQUIRE(harness().wait_for(1001.1));
  CHECK(harness().status_at(1001.1)->state() == msg::PLANNER_DEGRADED);
  harness().send(to_cloud(scan, 1001.3));
  harness().send(to_cloud(scan, 1001.4));  // pushes 1001.3 out of the pairing's queue
  std::this_thread::sleep_for(500ms);
  CHECK_FALSE(harness().status_at(1001.3));
  // The IMU comes back: pairs again, OK.
  harness().send(to_cloud(scan, 1002.0));
  harness().send(imu_at(1002.005, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for(1002.0));
  CHECK(harness().status_at(1002.0)->state() == msg::PLANNER_OK);
}

TEST_CASE("a cloud with no tunnel in view: stopped, and an empty blocked path",
          "[planner_component]") {
  Running running(125, "{}");
  TunnelScanSpec spec;  // open space: a floor, nothing else within range
  spec.radius_m = 1000.0;
  spec.flat_floor_height_m = 990.0;
  const TunnelScan scan = make_tunnel_scan(spec);
  harness().send(to_cloud(scan, 1000.0));
  harness().send(imu_at(1000.0, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for(1000.0));
  const msg::PlannerStatus status = *harness().status_at(1000.0);
  CHECK(status.state() == msg::PLANNER_STOPPED);
  CHECK_THAT(status.reason(), Catch::Contains("no tunnel walls in view"));
  CHECK_FALSE(status.stages().empty());
  const msg::Path path = *harness().path_at(1000.0);
  CHECK(path.status() == msg::PATH_BLOCKED);
  CHECK(path.poses().empty());
  CHECK(path.reason() == status.reason());
  CHECK(path.header().frame_id() == "os_lidar");
  const msg::Path centreline = *harness().centreline_at(1000.0);
  CHECK(centreline.status() == msg::PATH_BLOCKED);
  CHECK(centreline.poses().empty());
  CHECK(centreline.header().frame_id() == "os_lidar");

  // A cloud without a z field: invalid input, and the component keeps going.
  msg::PointCloud broken = to_cloud(straight_scan(), 1001.0);
  auto fields = broken.fields();
  fields[2].name("w");
  broken.fields(fields);
  harness().send(std::move(broken));
  harness().send(imu_at(1001.0, scan.specific_force_mps2()));
  harness().send(to_cloud(straight_scan(), 1002.0));
  harness().send(imu_at(1002.0, scan.specific_force_mps2()));
  REQUIRE(harness().wait_for(1002.0));
  CHECK(harness().status_at(1001.0)->state() == msg::PLANNER_INVALID_INPUT);
  CHECK_THAT(harness().status_at(1001.0)->reason(), Catch::Contains("no 'z' field"));
  CHECK(harness().path_at(1001.0)->status() == msg::PATH_INVALID);
  CHECK(harness().status_at(1002.0)->state() == msg::PLANNER_OK);
}

TEST_CASE("a braking vehicle's accelerometer: gravity from the filter", "[planner_component]") {
  // 2 s level at rest, then 0.6 s of braking at 1.5 m/s^2 (the follower slowing for a
  // bend): the specific force tilts by 0.15 rad, which levelled the scan wrongly and,
  // in bends, made the floor ahead an obstacle. The gravity the planner used shows in
  // the path's poses, whose z axis is its up: with the filter
  // (imu_filter.time_constant_s 5 s) it moves by a tenth of the tilt.
  const TunnelScan& scan = straight_scan();
  const Eigen::Vector3d level = scan.specific_force_mps2();
  const Eigen::Vector3d braking = level + Eigen::Vector3d(-1.5, 0.0, 0.0);
  auto tilt_of = [](const msg::Path& path) {
    const auto& q = path.poses().front().pose().orientation();
    const Eigen::Vector3d up = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()) * Eigen::Vector3d::UnitZ();
    return std::acos(std::clamp(up.z(), -1.0, 1.0));
  };
  for (const bool filtered : {true, false}) {
    Running running(filtered ? 124 : 125, filtered ? "{}" : "{imu_filter: {time_constant_s: 0}}");
    double t = 1000.0;
    for (int i = 0; i < 200; ++i, t += 0.01) harness().send(imu_at(t, level));
    for (int i = 0; i < 60; ++i, t += 0.01) harness().send(imu_at(t, braking));
    harness().send(to_cloud(scan, t - 0.005));
    harness().send(imu_at(t, braking));
    REQUIRE(harness().wait_for(t - 0.005));
    const msg::Path path = *harness().path_at(t - 0.005);
    INFO((filtered ? "filtered: " : "raw: ") << path.reason());
    REQUIRE(path.poses().size() >= 2);
    if (filtered) {
      CHECK(tilt_of(path) < 0.03);
    } else {
      CHECK(tilt_of(path) == Approx(std::atan(1.5 / level.norm())).margin(0.01));
    }
  }
}

std::string load_error(const std::string& planner_params) {
  try {
    const core::Deployment deployment =
        core::parse_deployment(deployment_yaml(125, planner_params), "planner.yaml");
    core::runtime::Process process(deployment, "only");
  } catch (const core::ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST_CASE("bad parameters fail at load, naming the field and the line", "[planner_component]") {
  SECTION("a planner group's field, out of its rule") {
    const std::string error = load_error("{attitude: {tunnel_diameter_m: -13}}");
    CHECK_THAT(error, Catch::Contains("planner.yaml:10:"));
    CHECK_THAT(error, Catch::Contains("attitude.tunnel_diameter_m"));
    CHECK_THAT(error, Catch::Contains("-13"));
  }
  SECTION("the component's own parameter") {
    const std::string error = load_error("{max_skew_s: 0}");
    CHECK_THAT(error, Catch::Contains("planner.yaml:10:"));
    CHECK_THAT(error, Catch::Contains("max_skew_s"));
    CHECK_THAT(error, Catch::Contains("[0.001, 1]"));
  }
  SECTION("an unknown key inside a group") {
    const std::string error = load_error("{lidar_from_imu: {rol_rad: 1}}");
    CHECK_THAT(error, Catch::Contains("planner.yaml:10:"));
    CHECK_THAT(error, Catch::Contains("rol_rad"));
  }
  SECTION("a wrong type") {
    const std::string error = load_error("{binning: {horizon_m: far}}");
    CHECK_THAT(error, Catch::Contains("binning.horizon_m"));
  }
  SECTION("good nested groups load") {
    CHECK(load_error("{attitude: {tunnel_diameter_m: 13}, max_skew_s: 0.01}").empty());
  }
}

}  // namespace
}  // namespace flisp::ugv::test
