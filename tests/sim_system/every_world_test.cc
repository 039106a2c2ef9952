// Every world shipped in config/worlds/ runs: from the UGV's start it meshes,
// the simulated OS1-64 sees the tunnel, and the UGV planner plans on that
// sweep a path forwards, inside the tunnel, as smooth as the paper's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "components/path_metrics/path_metrics.h"
#include "components/point_cloud_utils/point_cloud_fields.h"
#include "components/sim_world/world_file.h"
#include "components/sim_world/world_queries.h"
#include "tests/support/child_process.h"
#include "tests/uav_planner/sim_frames.h"

namespace {

std::vector<std::string> world_files() {
  std::vector<std::string> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(flisp::test::source_path("config/worlds"))) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every shipped world runs: the LiDAR sees it and the UGV planner plans in it") {
  const std::vector<std::string> files = world_files();
  REQUIRE(files.size() >= 11);  // the nine scenarios (the gate twice) and the field site
  for (const std::string& file : files) {
    INFO("world " << file);
    const flisp::sim::World world = flisp::sim::load_world_file(file);
    const flisp::uav::test::SimWorld sim(file);
    const auto frame = sim.scan(sim.start_station_m(), sim.start_heading_rad());
    const std::size_t points = frame.cloud.width() * frame.cloud.height();
    CHECK(flisp::cloud::count_finite_points(frame.cloud) > points / 2);

    INFO("planner: " << flisp::ugv::to_string(frame.ugv.status) << ": " << frame.ugv.reason);
    CHECK((frame.ugv.status == flisp::ugv::PlanStatus::ok ||
           frame.ugv.status == flisp::ugv::PlanStatus::degraded));
    const std::vector<Eigen::Vector3d>& path = frame.ugv.path_m;
    REQUIRE(path.size() >= 2);
    CHECK(path.back().x() > 10.0);  // forwards, in the LiDAR frame
    // On the drivable floor: the floor of a 13 m tunnel is ±3.25 m about the
    // true centreline (docs/worlds.md), less half the UGV's 0.8 m width.
    const flisp::sim::WorldQueries truth(world);
    double worst_lateral_m = 0.0;
    for (const Eigen::Vector3d& p : path) {
      const Eigen::Vector3d in_world = frame.world_from_lidar * p;
      worst_lateral_m = std::max(worst_lateral_m, std::abs(truth.locate(in_world).lateral_m));
    }
    CHECK(worst_lateral_m < 3.25 - 0.4);
    const double smoothness = flisp::metrics::path_smoothness(path);
    const double tortuosity = flisp::metrics::path_tortuosity(path);
    // Paper, Table III: S 0.016 rad, tau 1.03 over its frames; one frame with a
    // person to pass may turn more, never like the baselines (S 6-10 rad).
    CHECK(smoothness < 1.0);
    CHECK(tortuosity < 1.1);
    WARN(std::filesystem::path(file).stem().string()
         << ": " << flisp::ugv::to_string(frame.ugv.status) << ", " << path.size()
         << " waypoints to " << path.back().x() << " m, S " << smoothness << " rad, tau "
         << tortuosity << ", at most " << worst_lateral_m << " m off the centreline");
  }
}
