// The whole pipeline (stages 1-5 and the floor line) on synthetic scans with a
// known answer: the path must follow the tunnel's axis on its floor.
#include "components/ugv_planner/ugv_planner.h"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "components/ugv_planner/dynamic_binning.h"
#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

using test::make_tunnel_scan;
using test::TunnelScan;
using test::TunnelScanSpec;

struct PathError {
  double lateral_m = 0.0;  ///< worst horizontal distance from the tunnel axis
  double height_m = 0.0;   ///< worst height above/below the floor under the point
};

// Against the ray caster's ground truth, over the points up to max_x_m ahead.
PathError error_of(const TunnelScanSpec& spec, const TunnelScan& scan, const UgvPlan& plan,
                   double max_x_m = std::numeric_limits<double>::infinity()) {
  PathError error;
  for (const Eigen::Vector3d& p : plan.path_m) {
    if (p.x() > max_x_m) continue;
    const Eigen::Vector3d world = scan.world_from_lidar * p;
    const double lateral = test::lateral_offset_from_axis_m(spec, world);
    error.lateral_m = std::max(error.lateral_m, std::abs(lateral));
    error.height_m =
        std::max(error.height_m, std::abs(world.z() - test::floor_height_m(spec, lateral)));
  }
  return error;
}

// The path as the geometry of stages 1-8 gives it, to compare with the ray
// caster's truth: no pose correction (it bends the near path towards the
// vehicle's heading, and moves its start onto an off-centre vehicle, on purpose)
// and no pruning (one point per bin). Stage 9's own effect is tested at the end of
// this file, in pose_correction_test.cc and vehicle_entry_test.cc.
UgvPlannerParams geometric_params() {
  UgvPlannerParams params;
  params.pose_correction.yaw_shrink = 0.0;
  params.pose_correction.roll_shrink = 0.0;
  params.pose_correction.lateral_shrink = 0.0;
  params.path_pruning.collinear_tolerance_m = 0.0;
  return params;
}

UgvPlan plan_on(const TunnelScan& scan, const UgvPlannerParams& params = geometric_params()) {
  return plan(scan.view(), scan.specific_force_mps2(), params);
}

TEST_CASE("a centred LiDAR in a straight tunnel", "[planner]") {
  const TunnelScanSpec spec;
  const TunnelScan scan = make_tunnel_scan(spec);
  const UgvPlan p = plan_on(scan);
  REQUIRE(p.status == PlanStatus::ok);
  CHECK_THAT(p.reason, Catch::StartsWith("straight tunnel of diameter 13"));
  CHECK(p.shape == SegmentShape::straight);
  CHECK(p.yaw_rad == Approx(0.0).margin(0.003));
  CHECK(p.tunnel_diameter_m == Approx(13.0).margin(0.05));
  CHECK(p.tunnel_diameter_estimated);
  CHECK(p.step_m == Approx(3.0).margin(0.01));
  REQUIRE(p.path_m.size() == 17);
  CHECK(p.path_m.front().x() < 1.0);
  CHECK(p.path_m.back().x() == Approx(49.5).margin(1.0));
  for (const auto& point : p.path_m) CHECK(point.y() == Approx(0.0).margin(0.02));
  const PathError e = error_of(spec, scan, p);
  CHECK(e.lateral_m < 0.02);
  CHECK(e.height_m < 0.03);
  for (const char* stage : {"input", "attitude", "binning", "curvature_fit", "centreline",
                            "outliers", "floor", "total"}) {
    INFO(stage);
    CHECK(stage_duration_ms(p.timings, stage) >= 0.0);
  }
  CHECK(p.timings.back().stage == "total");
}

TEST_CASE("offset on the curved floor and rolled with it", "[planner]") {
  for (const double offset : {-2.0, 1.0, 2.5}) {
    TunnelScanSpec spec;
    spec.lateral_offset_m = offset;
    spec.roll_rad = std::asin(offset / spec.radius_m);
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO("offset " << offset << ": " << p.reason);
    REQUIRE(p.status == PlanStatus::ok);
    CHECK(p.roll_rad == Approx(spec.roll_rad).margin(1e-6));
    const PathError e = error_of(spec, scan, p);
    CHECK(e.lateral_m < 0.1);
    CHECK(e.height_m < 0.05);
  }
}

TEST_CASE("a LiDAR yawed in a straight tunnel: yaw recovered, path along the tunnel", "[planner]") {
  for (const double yaw : {-0.35, -0.1, 0.2}) {
    TunnelScanSpec spec;
    spec.yaw_rad = yaw;
    spec.pitch_rad = 0.02;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO("yaw " << yaw << ": " << p.reason);
    REQUIRE(p.status == PlanStatus::ok);
    CHECK(p.yaw_rad == Approx(yaw).margin(0.003));
    CHECK(p.pitch_rad == Approx(0.02).margin(1e-6));
    CHECK(p.step_m == Approx(dynamic_step_m(p.yaw_rad, BinningParams{})));
    CHECK(p.step_m < 3.0);  // finer bins when turned
    const PathError e = error_of(spec, scan, p);
    CHECK(e.lateral_m < 0.1);
    CHECK(e.height_m < 0.05);
  }
}

TEST_CASE("left and right bends: curved, the inner wall occluded, the centreline followed",
          "[planner]") {
  for (const bool left : {true, false}) {
    TunnelScanSpec spec;
    spec.curve_radius_m = 150.0;
    spec.curve_left = left;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO((left ? "left: " : "right: ") << p.reason);
    REQUIRE(p.status == PlanStatus::ok);
    CHECK(p.shape == SegmentShape::curved);
    const PathError e = error_of(spec, scan, p);
    CHECK(e.lateral_m < 0.15);
    CHECK(e.height_m < 0.05);
    // The path bends the right way: y = +-(rho - sqrt(rho^2 - x^2)), about 8 m at 49 m.
    const double x = p.path_m.back().x();
    const double bend = 150.0 - std::sqrt(150.0 * 150.0 - x * x);
    CHECK(x > 45.0);
    CHECK(p.path_m.back().y() == Approx(left ? bend : -bend).margin(0.3));
  }
}

TEST_CASE("a bend starting 15 m ahead, tighter (100 m)", "[planner]") {
  TunnelScanSpec spec;
  spec.curve_radius_m = 100.0;
  spec.curve_start_x_m = 15.0;
  spec.curve_left = false;
  const TunnelScan scan = make_tunnel_scan(spec);
  const UgvPlan p = plan_on(scan);
  REQUIRE(p.status == PlanStatus::ok);
  CHECK(p.shape == SegmentShape::curved);
  // Across the straight-to-arc junction: the walls bridged along their own shape,
  // the outer one followed by its trend, the centreline paired across the tunnel.
  CHECK(error_of(spec, scan, p, 30.0).lateral_m < 0.1);
  CHECK(error_of(spec, scan, p).lateral_m < 0.3);
}

TEST_CASE("a straight-to-arc transition into a 60 m bend: the path on the centreline",
          "[planner]") {
  // The closed loop's left and right turns: 20 m of straight, then a 60 m arc, whose
  // walls turn by 0.5 rad within the horizon. The quadratic per wall, the 1 m jump
  // rule against the last point and the midpoint at equal x put the path 2.1-2.4 m
  // off the centreline 48 m ahead; the outer wall was taken for an obstacle.
  for (const bool left : {true, false}) {
    TunnelScanSpec spec;
    spec.curve_radius_m = 60.0;
    spec.curve_start_x_m = 20.0;
    spec.curve_left = left;
    spec.range_noise_m = 0.02;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO((left ? "left: " : "right: ") << p.reason);
    REQUIRE((p.status == PlanStatus::ok || p.status == PlanStatus::degraded));
    CHECK(p.shape == SegmentShape::curved);
    CHECK(p.obstacle_points == 0);
    CHECK(p.path_m.back().x() > 40.0);
    CHECK(error_of(spec, scan, p).lateral_m < 0.35);
    CHECK_THAT(p.reason, !Catch::Contains("boundary inferred"));
  }
}

TEST_CASE("inside a 60 m bend, off-centre and turned: no boundary inferred, on the centreline",
          "[planner]") {
  for (const double offset : {-0.8, 0.8}) {
    TunnelScanSpec spec;
    spec.curve_radius_m = 60.0;
    spec.curve_start_x_m = -10.0;
    spec.lateral_offset_m = offset;
    spec.roll_rad = std::asin(offset / spec.radius_m);
    spec.yaw_rad = -0.1 * offset;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO("offset " << offset << ": " << p.reason);
    REQUIRE((p.status == PlanStatus::ok || p.status == PlanStatus::degraded));
    CHECK(p.obstacle_points == 0);
    CHECK(error_of(spec, scan, p, 40.0).lateral_m < 0.3);
  }
}

TEST_CASE("holes in the floor, noise and dropouts, a blind spot, a flat floor", "[planner]") {
  SECTION("water on the floor returns nothing") {
    TunnelScanSpec spec;
    spec.holes.push_back({4.0, 20.0, -3.0, 3.0});
    spec.holes.push_back({28.0, 40.0, -1.0, 4.0});
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO(p.reason);
    // Beyond the holes an OS1-64 sees only a few floor rings (they are metres apart
    // at 20 m and more), too few for a profile: the path height falls back to the
    // cross-section's invert, and the plan says so.
    REQUIRE(p.status == PlanStatus::degraded);
    CHECK_THAT(p.reason, Catch::Contains("floor projection") &&
                             Catch::Contains("from the tunnel cross-section's invert"));
    const PathError e = error_of(spec, scan, p);
    CHECK(e.lateral_m < 0.02);
    CHECK(e.height_m < 0.05);
    CHECK(p.path_m.size() == 17);
  }
  SECTION("2 cm range noise and 10 % dropouts, seeded") {
    for (const std::uint32_t seed : {1u, 2u}) {
      TunnelScanSpec spec;
      spec.range_noise_m = 0.02;
      spec.dropout_probability = 0.1;
      spec.yaw_rad = 0.1;
      spec.seed = seed;
      const TunnelScan scan = make_tunnel_scan(spec);
      const UgvPlan p = plan_on(scan);
      INFO("seed " << seed << ": " << p.reason);
      REQUIRE(p.status == PlanStatus::ok);
      CHECK(p.yaw_rad == Approx(0.1).margin(0.01));
      const PathError e = error_of(spec, scan, p);
      CHECK(e.lateral_m < 0.1);
      CHECK(e.height_m < 0.1);
    }
  }
  SECTION("a 5 m near-field blind spot") {
    TunnelScanSpec spec;
    spec.blind_range_m = 5.0;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    REQUIRE(p.status == PlanStatus::ok);
    CHECK(error_of(spec, scan, p).lateral_m < 0.02);
    CHECK(p.path_m.front().x() < 1.0);  // bridged back to the vehicle
  }
  SECTION("a flat floor 1.5 m above the invert") {
    TunnelScanSpec spec;
    spec.flat_floor_height_m = 1.5;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    REQUIRE(p.status == PlanStatus::ok);
    const PathError e = error_of(spec, scan, p);
    CHECK(e.lateral_m < 0.02);
    CHECK(e.height_m < 0.03);
  }
}

// Smallest horizontal distance from the path (as a polyline, in the world) to the
// surface of any person.
double clearance_to_people_m(const TunnelScanSpec& spec, const TunnelScan& scan,
                             const UgvPlan& plan) {
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < plan.path_m.size(); ++i) {
    const Eigen::Vector3d a = scan.world_from_lidar * plan.path_m[i];
    const Eigen::Vector3d b = scan.world_from_lidar * plan.path_m[i + 1];
    for (int k = 0; k <= 100; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (k / 100.0);
      for (const test::Person& person : spec.people) {
        const double d = std::hypot(p.x() - person.x_m, p.y() - person.y_m) - person.radius_m;
        clearance = std::min(clearance, d);
      }
    }
  }
  return clearance;
}

TEST_CASE("people beside the corridor leave the path alone", "[planner]") {
  TunnelScanSpec spec;
  const UgvPlan clear = plan_on(make_tunnel_scan(spec));
  spec.people.push_back({15.0, -2.0});
  spec.people.push_back({22.0, 1.5});
  const UgvPlan beside = plan_on(make_tunnel_scan(spec));
  REQUIRE(beside.status == PlanStatus::ok);
  CHECK(beside.obstacle_points == 0);
  CHECK(beside.avoided.empty());
  REQUIRE(beside.path_m.size() == clear.path_m.size());
  for (std::size_t i = 0; i < clear.path_m.size(); ++i) {
    CHECK((beside.path_m[i] - clear.path_m[i]).norm() < 0.02);
  }
}

TEST_CASE("people in the corridor are passed at W_v/2 + M_s or more (stage 8)", "[planner]") {
  const UgvPlannerParams defaults;
  const double required = defaults.avoidance.firefly.required_clearance_m();  // 0.9 m
  struct Case {
    const char* name;
    std::vector<test::Person> people;
    double curve_radius_m;
    bool avoided;  // false: they leave the corridor free, the path goes straight on
  };
  const std::vector<Case> cases = {
      {"one on the axis", {{12.0, 0.0}}, 0.0, true},
      {"one off-centre, 0.35 m from the path", {{12.0, 0.6}}, 0.0, true},
      {"one 0.75 m from the path", {{12.0, -1.0}}, 0.0, true},
      {"two on both sides, 1.35 m from the path", {{10.0, 1.6}, {10.5, -1.6}}, 0.0, false},
      {"several along the tunnel", {{9.0, 0.3}, {20.0, -0.4}, {30.0, 0.0}}, 0.0, true},
      {"one in a left bend", {{15.0, 0.0}}, 200.0, true},
  };
  for (const Case& c : cases) {
    TunnelScanSpec spec;
    spec.people = c.people;
    spec.curve_radius_m = c.curve_radius_m;
    const TunnelScan scan = make_tunnel_scan(spec);
    for (const UgvPlannerParams& params : {geometric_params(), defaults}) {
      const UgvPlan p = plan_on(scan, params);
      INFO(c.name << ": " << p.reason);
      // degraded is allowed: a person on the path hides the floor behind it, which
      // then is bridged over more than max_bridge_length_m.
      REQUIRE((p.status == PlanStatus::ok || p.status == PlanStatus::degraded));
      CHECK(p.avoided.empty() == !c.avoided);
      CHECK(clearance_to_people_m(spec, scan, p) >= required - 0.02);
      CHECK(p.path_m.back().x() > 40.0);
    }
  }
  SECTION("back on the axis after a single person") {
    TunnelScanSpec spec;
    spec.people = {{12.0, 0.0}};
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    REQUIRE(!p.path_m.empty());
    REQUIRE(p.avoided.size() == 1);
    CHECK(std::abs(p.avoided.front().offset_m) >= required);
    for (const Eigen::Vector3d& point : p.path_m) {
      if (point.x() > 25.0) CHECK(std::abs(point.y()) < 0.1);
    }
  }
}

TEST_CASE("a person on the axis is passed on the side the vehicle is on", "[planner]") {
  // Eq. (19) is symmetric for an obstacle on the axis: which side won flipped from
  // frame to frame in the closed loop, and the vehicle crawled.
  for (const double offset : {-0.4, 0.4}) {
    TunnelScanSpec spec;
    spec.people = {{12.0, 0.0}};
    spec.lateral_offset_m = offset;
    spec.roll_rad = std::asin(offset / spec.radius_m);
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO("offset " << offset << ": " << p.reason);
    REQUIRE(p.status == PlanStatus::ok);
    REQUIRE(p.avoided.size() == 1);
    CHECK(p.avoided.front().side == (offset > 0.0 ? 1 : -1));
    CHECK(p.avoided.front().y_best_m * offset > 0.0);
  }
}

TEST_CASE("beside a person, off the axis on the curved floor: not blocked", "[planner]") {
  // The vehicle 1.3 m right of the axis, rolled on the invert, passing a person at
  // +0.5 m 2.6 m ahead: the floor beside the vehicle is out of view, and the person's
  // lowest returns were taken for it, which put stage 8's floor 0.2-0.7 m high and
  // made the floor across the tunnel an obstacle ("blocked", the closed loop's stop
  // 2 m before the person).
  TunnelScanSpec spec;
  spec.people = {{2.6, 1.8}};  // world y: the LiDAR stands at y = -1.3 from the axis
  spec.lateral_offset_m = -1.3;
  spec.roll_rad = std::asin(-1.3 / spec.radius_m);
  spec.range_noise_m = 0.015;
  const TunnelScan scan = make_tunnel_scan(spec);
  for (const UgvPlannerParams& params : {geometric_params(), UgvPlannerParams{}}) {
    const UgvPlan p = plan_on(scan, params);
    INFO(p.reason);
    REQUIRE((p.status == PlanStatus::ok || p.status == PlanStatus::degraded));
    CHECK(clearance_to_people_m(spec, scan, p) >= 0.9 - 0.02);
  }
}

TEST_CASE("an off-centre vehicle: the path starts on it and joins the axis", "[planner]") {
  TunnelScanSpec spec;
  spec.lateral_offset_m = 1.3;
  spec.roll_rad = std::asin(1.3 / spec.radius_m);
  const TunnelScan scan = make_tunnel_scan(spec);
  const UgvPlan p = plan_on(scan, UgvPlannerParams{});
  REQUIRE(p.status == PlanStatus::ok);
  CHECK(p.vehicle_entry_m == Approx(1.3).margin(0.05));
  REQUIRE(p.path_m.size() >= 2);
  // At the LiDAR (in the aligned frame: the rolled LiDAR's own y is tilted).
  const Eigen::Vector3d start = p.aligned_from_lidar * p.path_m.front();
  CHECK(std::abs(start.y()) < 0.05);
  CHECK(std::abs(start.x()) < 0.05);
  // On the axis (1.3 m right of the LiDAR) from 1.5 * 1.3 / tan(0.2) = 9.6 m on.
  for (const Eigen::Vector3d& point : p.path_m) {
    const double lateral = test::lateral_offset_from_axis_m(spec, scan.world_from_lidar * point);
    if (point.x() > 10.0) CHECK(std::abs(lateral) < 0.05);
  }
  // The centreline output stays on the axis.
  REQUIRE(!p.centreline_m.empty());
  for (const Eigen::Vector3d& point : p.centreline_m) {
    CHECK(std::abs(test::lateral_offset_from_axis_m(spec, scan.world_from_lidar * point)) < 0.05);
  }
}

TEST_CASE("a gate's face in the wall crop: the opening is driven through", "[planner]") {
  // The field site's entrance: a 1.5 m thick gate with a 5 x 4.5 m opening whose
  // face is 1.7 m ahead, then the LiDAR inside the opening: the crop's circle fit
  // was 0.36 m RMS off and the plan stopped on every frame.
  for (const double gate_x : {2.45, 0.45, -1.5}) {
    TunnelScanSpec spec;
    spec.gates.push_back({gate_x, 1.5, 5.0, 4.5});
    spec.range_noise_m = 0.015;
    const TunnelScan scan = make_tunnel_scan(spec);
    UgvPlannerParams params;
    params.attitude.tunnel_diameter_m = 13.0;
    const UgvPlan p = plan_on(scan, params);
    INFO("gate at " << gate_x << ": " << p.reason);
    REQUIRE((p.status == PlanStatus::ok || p.status == PlanStatus::degraded));
    CHECK(p.path_m.back().x() > 10.0);
    for (const Eigen::Vector3d& point : p.path_m) CHECK(std::abs(point.y()) < 2.5 - 0.9 + 0.05);
    CHECK(std::abs(p.yaw_rad) < 0.005);
  }
}

TEST_CASE("the centreline output: P_fit before avoidance, empty with the path", "[planner]") {
  TunnelScanSpec spec;
  spec.people = {{12.0, 0.0}};
  const TunnelScan scan = make_tunnel_scan(spec);
  const UgvPlan p = plan_on(scan, UgvPlannerParams{});
  INFO(p.reason);
  // degraded is allowed: the person hides the floor behind it (bridged far).
  REQUIRE((p.status == PlanStatus::ok || p.status == PlanStatus::degraded));
  REQUIRE(p.avoided.size() == 1);
  REQUIRE(p.centreline_m.size() >= 10);
  double path_off = 0.0;
  for (const Eigen::Vector3d& point : p.path_m) path_off = std::max(path_off, std::abs(point.y()));
  CHECK(path_off > 0.9);  // the path passes the person
  for (const Eigen::Vector3d& point : p.centreline_m) {
    CHECK(std::abs(point.y()) < 0.05);  // the centreline does not
    CHECK(point.z() == Approx(-1.2).margin(0.05));  // on the floor
  }
  for (std::size_t i = 1; i < p.centreline_m.size(); ++i)
    CHECK(p.centreline_m[i].x() > p.centreline_m[i - 1].x());
  TunnelScanSpec row;
  for (const double y : {-2.4, -1.2, 0.0, 1.2, 2.4}) row.people.push_back({12.0, y});
  const UgvPlan blocked = plan_on(make_tunnel_scan(row));
  CHECK(blocked.status == PlanStatus::stopped);
  CHECK(blocked.centreline_m.empty());
}

TEST_CASE("a row of people with no gap wide enough stops the plan (stage 8 infeasible)",
          "[planner]") {
  TunnelScanSpec spec;
  for (const double y : {-2.4, -1.2, 0.0, 1.2, 2.4}) spec.people.push_back({12.0, y});
  const UgvPlan p = plan_on(make_tunnel_scan(spec));
  CHECK(p.status == PlanStatus::stopped);
  CHECK_THAT(p.reason, Catch::StartsWith("blocked: ") && Catch::Contains("widest gap"));
  CHECK(p.path_m.empty());
}

TEST_CASE("an unorganized cloud plans the same path", "[planner]") {
  TunnelScanSpec spec;
  spec.yaw_rad = -0.15;
  spec.range_noise_m = 0.01;
  const TunnelScan scan = make_tunnel_scan(spec);
  const UgvPlan organized = plan_on(scan);
  const UgvPlan flat = plan_on(test::unorganized(scan, 9));
  REQUIRE(flat.status == PlanStatus::ok);
  CHECK(flat.yaw_rad == Approx(organized.yaw_rad).margin(0.01));
  CHECK(error_of(spec, scan, flat).lateral_m < 0.1);
}

TEST_CASE("degraded: a plan, with the fallback named", "[planner]") {
  SECTION("a configured diameter that the walls contradict") {
    UgvPlannerParams params;
    params.attitude.tunnel_diameter_m = 10.0;
    const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
    const UgvPlan p = plan_on(scan, params);
    REQUIRE(p.status == PlanStatus::degraded);
    CHECK_THAT(p.reason, Catch::Contains("the configured tunnel_diameter_m is 10 m"));
    CHECK_FALSE(p.path_m.empty());
  }
  SECTION("one wall never in the band: inferred from the other") {
    const TunnelScanSpec spec;
    TunnelScan scan = make_tunnel_scan(spec);
    for (std::size_t i = 0; i < scan.rows * scan.cols; ++i) {
      float* point = &scan.xyzi[4 * i];
      if (point[0] > 5.0f && point[1] < -3.0f && point[2] > 2.0f)
        point[0] = point[1] = point[2] = std::nanf("");
    }
    const UgvPlan p = plan_on(scan);
    REQUIRE(p.status == PlanStatus::degraded);
    CHECK_THAT(p.reason, Catch::Contains(
                             "right boundary inferred from the left one and the tunnel diameter"));
    CHECK(error_of(spec, scan, p).lateral_m < 0.05);
  }
}

}  // namespace
TEST_CASE("stage 9 with its defaults: the straight path pruned, the yawed start bent towards the "
          "vehicle, the far path exact", "[planner]") {
  SECTION("straight and centred: a few points, all on the axis") {
    const TunnelScanSpec spec;
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan(scan.view(), scan.specific_force_mps2(), UgvPlannerParams{});
    REQUIRE(p.status == PlanStatus::ok);
    CHECK(p.path_m.size() <= 6);
    CHECK(p.points_pruned + p.path_m.size() == 17);
    CHECK(p.path_m.back().x() > 45.0);
    CHECK(error_of(spec, scan, p).lateral_m < 0.05);
  }
  SECTION("yawed 0.2 rad: the first segment turns part of the way to the vehicle's heading") {
    TunnelScanSpec spec;
    spec.yaw_rad = 0.2;
    const TunnelScan scan = make_tunnel_scan(spec);
    UgvPlannerParams unpruned;
    unpruned.path_pruning.collinear_tolerance_m = 0.0;
    const UgvPlan bent = plan(scan.view(), scan.specific_force_mps2(), unpruned);
    const UgvPlan exact = plan_on(scan);
    REQUIRE(bent.status == PlanStatus::ok);
    REQUIRE(bent.pose_correction_applied);
    REQUIRE(bent.path_m.size() == exact.path_m.size());
    // The tunnel runs at -0.2 rad in the LiDAR frame; the correction turns the
    // first segment by 0.3 * 0.2 * (1 - 1/n_t) towards the LiDAR's x axis.
    const auto heading = [](const UgvPlan& p) {
      const Eigen::Vector3d d = p.path_m[1] - p.path_m[0];
      return std::atan2(d.y(), d.x());
    };
    const double n_t = static_cast<double>(bent.pose_transition_points);
    CHECK(heading(exact) == Approx(-0.2).margin(0.02));
    CHECK(heading(bent) - heading(exact) == Approx(0.06 * (1.0 - 1.0 / n_t)).margin(0.005));
    // The start stays where planned (on the axis, where the centred LiDAR is: the
    // vehicle entry moves it by the estimate's sub-micrometre offset only).
    CHECK((bent.path_m.front() - exact.path_m.front()).norm() < 1e-6);
    for (std::size_t i = bent.pose_transition_points; i < bent.path_m.size(); ++i) {
      CHECK((bent.path_m[i] - exact.path_m[i]).norm() < 1e-9);
    }
  }
}

TEST_CASE("UgvPlanner: the step-loss stop (stage 10) watches the view's reach frame by frame",
          "[planner]") {
  // A short view: the LiDAR sees 25 m; the path is still extrapolated to 50 m.
  TunnelScanSpec spec;
  spec.max_range_m = 25.0;
  spec.cols = 512;
  const TunnelScan short_view = make_tunnel_scan(spec);
  spec.max_range_m = 120.0;
  const TunnelScan full_view = make_tunnel_scan(spec);

  UgvPlannerParams params;
  params.step_loss.min_reach_m = 30.0;  // so that 25 m is too short
  params.step_loss.resume_reach_m = 40.0;
  params.step_loss.resume_frames = 3;
  UgvPlanner planner(params);
  const auto run = [&planner](const TunnelScan& scan) {
    return planner.plan(scan.view(), scan.specific_force_mps2());
  };

  const UgvPlan first = run(full_view);
  REQUIRE(first.status == PlanStatus::ok);
  CHECK(first.view_reach_m > 45.0);
  // The free function has no memory and plans on the short view.
  const UgvPlan stateless = plan(short_view.view(), short_view.specific_force_mps2(), params);
  INFO(stateless.reason);
  REQUIRE(stateless.status != PlanStatus::stopped);
  CHECK(stateless.view_reach_m == Approx(25.0).margin(3.0));

  const UgvPlan stopped = run(short_view);
  CHECK(stopped.status == PlanStatus::stopped);
  CHECK_THAT(stopped.reason, Catch::StartsWith("step loss: "));
  CHECK(stopped.path_m.empty());
  // It stays stopped until the view has been long enough for resume_frames frames.
  CHECK(run(full_view).status == PlanStatus::stopped);
  CHECK(run(full_view).status == PlanStatus::stopped);
  CHECK(run(full_view).status == PlanStatus::ok);

  CHECK(run(short_view).status == PlanStatus::stopped);
  planner.reset();
  CHECK(run(full_view).status == PlanStatus::ok);
}

TEST_CASE("a sluice gate: through a wide opening, stopped by a narrow or closed one",
          "[planner]") {
  SECTION("a 4 m x 3.5 m opening: the path goes through it, on the axis") {
    TunnelScanSpec spec;
    spec.gates.push_back({20.0, 0.4, 4.0, 3.5});
    const TunnelScan scan = make_tunnel_scan(spec);
    const UgvPlan p = plan_on(scan);
    INFO(p.reason);
    REQUIRE(!p.path_m.empty());
    CHECK(p.path_m.back().x() > 30.0);  // as far as the floor is seen through the opening
    CHECK(p.avoided.empty());
    CHECK(error_of(spec, scan, p).lateral_m < 0.3);
    // The floor beyond the opening is seen: the view reaches past the gate.
    CHECK(p.view_reach_m > 22.0);
  }
  SECTION("a 1.2 m opening is narrower than the vehicle and its margins") {
    TunnelScanSpec spec;
    spec.gates.push_back({20.0, 0.4, 1.2, 3.5});
    const UgvPlan p = plan_on(make_tunnel_scan(spec));
    CHECK(p.status == PlanStatus::stopped);
    CHECK_THAT(p.reason, Catch::StartsWith("blocked: "));
  }
  SECTION("a closed gate: the path ends short of it; close to it, stopped") {
    TunnelScanSpec spec;
    spec.gates.push_back({15.0, 0.4, 0.0, 0.0});
    const UgvPlan far = plan_on(make_tunnel_scan(spec));
    INFO(far.reason);
    CHECK(far.status == PlanStatus::degraded);
    REQUIRE(!far.path_m.empty());
    CHECK(far.path_m.back().x() <= 14.8 - 0.9 + 1e-6);  // half a vehicle + margin short
    spec.gates.front().x_m = 5.0;
    const UgvPlan near = plan_on(make_tunnel_scan(spec));
    CHECK(near.status == PlanStatus::stopped);
    CHECK(near.path_m.empty());
  }
}

}  // namespace flisp::ugv
