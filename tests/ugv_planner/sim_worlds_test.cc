// The planner on simulated OS1-64 sweeps of the shipped worlds (sim_scan.h), where
// the closed-loop mission found it failing: the field site's entrance gate in the
// wall crop, the curved worlds' walls, a person beside the vehicle.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "components/ugv_planner/ugv_planner.h"
#include "tests/ugv_planner/sim_scan.h"

namespace flisp::ugv {
namespace {

// The mission's planner parameters (config/missions/tunnel.yaml).
UgvPlannerParams mission_params() {
  UgvPlannerParams params;
  params.attitude.tunnel_diameter_m = 13.0;
  return params;
}

bool planned(const UgvPlan& p) {
  return p.status == PlanStatus::ok || p.status == PlanStatus::degraded;
}

// Worst |lateral| from the true centreline over the path points in the tunnel and
// at most max_x_m ahead.
double worst_lateral_m(const test::SimWorldScanner& world, const test::SimScan& scan,
                       const std::vector<Eigen::Vector3d>& path, double max_x_m = 1e9) {
  double worst = 0.0;
  for (const Eigen::Vector3d& p : path) {
    const Eigen::Vector3d w = scan.world_from_lidar * p;
    if (world.station_of(w) > world.end_station_m() || p.x() > max_x_m) continue;
    worst = std::max(worst, std::abs(world.lateral_of(w)));
  }
  return worst;
}

TEST_CASE("the field site's entrance gate: planned from 4 m before to 4 m past it, through the opening",
          "[sim_worlds]") {
  // The gate (1.5 m thick, 5 m wide opening): its face in the wall crop stopped every
  // frame from 2 m before it ("0.36 m RMS off a circle").
  const test::SimWorldScanner world("config/worlds/field_site.yaml");
  const double gate = world.gate_station_m("entrance");
  for (double station = gate - 4.0; station <= gate + 4.0; station += 0.5) {
    for (const double lateral : {-0.4, 0.0, 0.4}) {
      const test::SimScan scan = world.scan({station, lateral, 0.03, 0.0});
      const UgvPlan p = plan(scan.view(), scan.specific_force_mps2, mission_params());
      INFO("station " << station << ", lateral " << lateral << ": " << p.reason);
      REQUIRE(planned(p));
      CHECK(std::abs(p.yaw_rad - 0.03) < 0.01);
      for (const Eigen::Vector3d& point : p.path_m) {
        const Eigen::Vector3d w = scan.world_from_lidar * point;
        const double s = world.station_of(w);
        if (s > gate - 0.5 && s < gate + 2.0) CHECK(std::abs(world.lateral_of(w)) < 2.5 - 0.4);
      }
    }
  }
}

TEST_CASE("the curved worlds: never blocked by a wall, the path near the centreline",
          "[sim_worlds]") {
  // Straight-to-arc transitions and arcs of 50-60 m radius: the path was 2.1-3.6 m
  // off the centreline at the horizon, the straight fallback ran into the outer wall
  // ("blocked: obstacle at 5-31 m"), "boundary inferred" on most frames.
  for (const std::string name : {"left_turn", "right_turn", "consecutive_curves"}) {
    const test::SimWorldScanner world("config/worlds/" + name + ".yaml");
    for (double station = 10.0; station <= 80.0; station += 7.0) {
      for (const double lateral : {-0.5, 0.5}) {
        const test::SimScan scan = world.scan({station, lateral, -0.1 * lateral, 0.0});
        const UgvPlan p = plan(scan.view(), scan.specific_force_mps2, mission_params());
        INFO(name << " station " << station << ", lateral " << lateral << ": " << p.reason);
        REQUIRE(planned(p));
        CHECK(p.obstacle_points == 0);
        CHECK(worst_lateral_m(world, scan, p.centreline_m, 30.0) < 0.3);
        CHECK(worst_lateral_m(world, scan, p.centreline_m) < 0.8);
      }
    }
  }
}

TEST_CASE("straight_one_person: passed beside the person, never stopped", "[sim_worlds]") {
  // The closed loop passed the person (station 40, 0.5 m left) at 1.3 m right of the
  // centreline, rolled on the invert, and stopped 2 m before it: the person's lowest
  // returns were taken for the floor beside the vehicle.
  const test::SimWorldScanner world("config/worlds/straight_one_person.yaml");
  for (double station = 30.0; station <= 41.0; station += 0.5) {
    const test::SimScan scan = world.scan({station, -1.3, 0.0, 0.0});
    const UgvPlan p = plan(scan.view(), scan.specific_force_mps2, mission_params());
    INFO("station " << station << ": " << p.reason);
    REQUIRE(planned(p));
    // The path keeps W_v/2 + M_s from the person's surface.
    for (std::size_t i = 0; i + 1 < p.path_m.size(); ++i) {
      for (int k = 0; k <= 20; ++k) {
        const Eigen::Vector3d w =
            scan.world_from_lidar * (p.path_m[i] + (p.path_m[i + 1] - p.path_m[i]) * (k / 20.0));
        const double along = world.station_of(w) - 40.0;
        const double across = world.lateral_of(w) - 0.5;
        CHECK(std::hypot(along, across) - 0.25 > 0.9 - 0.05);
      }
    }
  }
}

}  // namespace
}  // namespace flisp::ugv
