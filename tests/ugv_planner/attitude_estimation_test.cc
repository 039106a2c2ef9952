// Stage 1: roll/pitch from the specific force, yaw from wall normals (eq. 1),
// the fused attitude (eq. 2) and the tunnel cross-section.
#include "components/ugv_planner/attitude_estimation.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "tests/ugv_planner/tunnel_scan.h"

namespace flisp::ugv {
namespace {

using test::make_tunnel_scan;
using test::TunnelScan;
using test::TunnelScanSpec;

// Yaw tolerances, radians: noise-free scans, and 2 cm range noise with 10 % dropouts.
constexpr double kYawToleranceRad = 0.003;      // 0.17 deg
constexpr double kNoisyYawToleranceRad = 0.01;  // 0.57 deg

AttitudeEstimate estimate(const TunnelScan& scan, const AttitudeParams& params = AttitudeParams{}) {
  return estimate_attitude(scan.view(), scan.specific_force_mps2(), params);
}

TEST_CASE("roll and pitch from the specific force", "[attitude]") {
  const double g = 9.80665;
  RollPitch rp = roll_pitch_from_specific_force({0.0, 0.0, g});
  CHECK(rp.roll_rad == Approx(0.0).margin(1e-12));
  CHECK(rp.pitch_rad == Approx(0.0).margin(1e-12));
  CHECK(rp.level_from_lidar.angularDistance(Eigen::Quaterniond::Identity()) < 1e-12);

  // A LiDAR rolled by r and pitched by p (world_from_lidar = Ry(p) Rx(r)).
  const double r = 0.3, p = -0.15;
  const Eigen::Matrix3d world_from_lidar = (Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                                               .toRotationMatrix();
  rp = roll_pitch_from_specific_force(world_from_lidar.transpose() * Eigen::Vector3d(0.0, 0.0, g));
  CHECK(rp.roll_rad == Approx(r));
  CHECK(rp.pitch_rad == Approx(p));
  CHECK(rp.level_from_lidar.toRotationMatrix().isApprox(world_from_lidar, 1e-12));
}

TEST_CASE("eq. (1): the yaw from the wall normal, with its sign", "[attitude]") {
  for (const double yaw : {-1.2, -0.35, -0.01, 0.0, 0.01, 0.2, 1.2}) {
    // The tunnel's left direction seen from a LiDAR turned left by `yaw`.
    const Eigen::Vector3d left(std::sin(yaw), std::cos(yaw), 0.0);
    CHECK(yaw_from_wall_normal(left) == Approx(yaw).margin(1e-7));
    // A vertical component (upper walls) does not change it.
    CHECK(yaw_from_wall_normal(left + Eigen::Vector3d(0.0, 0.0, 0.7)) == Approx(yaw).margin(1e-7));
  }
}

TEST_CASE("eq. (2): the fused attitude maps the LiDAR frame onto the tunnel's", "[attitude]") {
  const double roll = 0.2, pitch = 0.05, yaw = -0.3;
  const Eigen::Matrix3d world_from_lidar = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                               .toRotationMatrix();
  const RollPitch rp =
      roll_pitch_from_specific_force(world_from_lidar.transpose() * Eigen::Vector3d::UnitZ() * 9.8);
  const Eigen::Quaterniond q_d = fuse_yaw(rp.level_from_lidar, yaw);
  CHECK(q_d.toRotationMatrix().isApprox(world_from_lidar, 1e-9));
  // The paper's form of the yaw quaternion: [cos(theta/2), 0, 0, sin(theta/2)].
  const Eigen::Quaterniond turn = q_d * rp.level_from_lidar.conjugate();
  CHECK(turn.w() == Approx(std::cos(yaw / 2)));
  CHECK(turn.z() == Approx(std::sin(yaw / 2)));
}

TEST_CASE("yaw of a LiDAR turned in a straight tunnel", "[attitude]") {
  for (const double yaw : {-0.35, -0.2, -0.05, 0.0, 0.05, 0.2, 0.35}) {
    TunnelScanSpec spec;
    spec.yaw_rad = yaw;
    const AttitudeEstimate a = estimate(make_tunnel_scan(spec));
    INFO("yaw " << yaw);
    REQUIRE(a.yaw.valid);
    CHECK(a.yaw.yaw_rad == Approx(yaw).margin(kYawToleranceRad));
    CHECK(a.yaw.normals_used == 30);
    CHECK(a.cross_section.valid);
    CHECK(a.tunnel_diameter_m == Approx(13.0).margin(0.05));
    CHECK(a.diameter_estimated);
  }
}

TEST_CASE("yaw with range noise and dropouts", "[attitude]") {
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    TunnelScanSpec spec;
    spec.yaw_rad = 0.1;
    spec.range_noise_m = 0.02;
    spec.dropout_probability = 0.1;
    spec.seed = seed;
    const AttitudeEstimate a = estimate(make_tunnel_scan(spec));
    INFO("seed " << seed);
    REQUIRE(a.yaw.valid);
    CHECK(a.yaw.yaw_rad == Approx(0.1).margin(kNoisyYawToleranceRad));
    CHECK(a.tunnel_diameter_m == Approx(13.0).margin(0.1));
  }
}

TEST_CASE("a LiDAR offset on the curved floor and rolled with it", "[attitude]") {
  TunnelScanSpec spec;
  spec.lateral_offset_m = 2.0;
  spec.roll_rad = std::asin(2.0 / 6.5);  // standing on the invert's slope
  spec.pitch_rad = 0.03;
  spec.yaw_rad = -0.1;
  const AttitudeEstimate a = estimate(make_tunnel_scan(spec));
  CHECK(a.roll_pitch.roll_rad == Approx(spec.roll_rad).margin(1e-6));
  CHECK(a.roll_pitch.pitch_rad == Approx(0.03).margin(1e-6));
  REQUIRE(a.yaw.valid);
  CHECK(a.yaw.yaw_rad == Approx(-0.1).margin(kYawToleranceRad));
  REQUIRE(a.cross_section.valid);
  // The axis seen from the LiDAR in the aligned frame: 2 m to its right, and above
  // it by the invert's depth under the LiDAR less the 1.2 m mounting height.
  CHECK(a.cross_section.centre_y_m == Approx(-2.0).margin(0.02));
  CHECK(a.cross_section.centre_z_m == Approx(std::sqrt(6.5 * 6.5 - 4.0) - 1.2).margin(0.02));
  CHECK(a.cross_section.radius_m == Approx(6.5).margin(0.02));
}

TEST_CASE("an unorganized cloud gives the same attitude (hash-grid neighbours)", "[attitude]") {
  TunnelScanSpec spec;
  spec.yaw_rad = 0.25;
  spec.range_noise_m = 0.01;
  const TunnelScan scan = make_tunnel_scan(spec);
  const AttitudeEstimate organized = estimate(scan);
  const AttitudeEstimate flat = estimate(test::unorganized(scan, 5));
  REQUIRE(flat.yaw.valid);
  CHECK(flat.yaw.yaw_rad == Approx(0.25).margin(kNoisyYawToleranceRad));
  CHECK(flat.yaw.yaw_rad == Approx(organized.yaw.yaw_rad).margin(kNoisyYawToleranceRad));
  CHECK(flat.tunnel_diameter_m == Approx(13.0).margin(0.1));
}

TEST_CASE("the crop comes from the field of view, not the prototype's box", "[attitude]") {
  // The prototype's crop, x in [-2, 2] m, z in [2, 9] m: empty for an OS1-64 level
  // 1.2 m above the floor of a 13 m tunnel (the walls beside it are seen up to ~1.9 m).
  const TunnelScan scan = make_tunnel_scan(TunnelScanSpec{});
  std::size_t in_prototype_box = 0;
  scan.view().for_each([&](const Eigen::Vector3f& p, std::size_t) {
    if (std::abs(p.x()) <= 2.0f && p.z() >= 2.0f && p.z() <= 9.0f) ++in_prototype_box;
  });
  CHECK(in_prototype_box == 0);
  const WallCrop crop = crop_walls(scan.view(), Eigen::Quaterniond::Identity(), AttitudeParams{});
  CHECK(crop.points_level.size() > 500);
  float highest = 0.0f;
  for (const auto& p : crop.points_level) {
    CHECK(std::abs(p.x()) <= 2.0f);
    CHECK(p.z() >= 0.0f);
    highest = std::max(highest, p.z());
  }
  // The top beam (16.6 deg) meets the wall beside the LiDAR about 1.6-1.7 m above it.
  CHECK(highest > 1.4f);
  CHECK(highest < 2.0f);
  // Normals are flipped towards +y, the lowest-curvature ones summed.
  const auto normals =
      estimate_wall_normals(scan.view(), crop, Eigen::Quaterniond::Identity(), AttitudeParams{});
  CHECK(normals.size() == 128);
  for (const auto& n : normals) {
    CHECK(n.normal_level.y() >= 0.0);
    CHECK(n.curvature >= 0.0);
  }
}

TEST_CASE("no walls in view, or not a tunnel", "[attitude]") {
  SECTION("open space: a floor and nothing within range") {
    TunnelScanSpec spec;
    spec.radius_m = 1000.0;
    spec.flat_floor_height_m = 990.0;
    const AttitudeEstimate a = estimate(make_tunnel_scan(spec));
    CHECK_FALSE(a.yaw.valid);
    CHECK(a.yaw.yaw_rad == 0.0);
    CHECK_THAT(a.yaw.reason,
               Catch::Contains("wall normals beside the LiDAR (need 30); yaw taken as 0"));
    CHECK_FALSE(a.cross_section.valid);
    CHECK_THAT(a.cross_section.reason, Catch::Contains("no tunnel walls in view"));
    CHECK(a.tunnel_diameter_m == 0.0);
  }
  SECTION("a hall 80 m across") {
    TunnelScanSpec spec;
    spec.radius_m = 40.0;
    const AttitudeEstimate a = estimate(make_tunnel_scan(spec));
    CHECK_FALSE(a.cross_section.valid);
    CHECK_THAT(a.cross_section.reason, Catch::Contains("outside [2, 30] m: not a tunnel"));
  }
  SECTION("too few normals: yaw 0 with a reason") {
    std::vector<SurfaceNormal> normals(10, SurfaceNormal{Eigen::Vector3d::UnitY(), 0.01, 0});
    const WallYaw yaw = yaw_from_wall_normals(normals, AttitudeParams{});
    CHECK_FALSE(yaw.valid);
    CHECK(yaw.reason == "only 10 wall normals beside the LiDAR (need 30); yaw taken as 0");
  }
  SECTION("normals of a floor carry no yaw") {
    std::vector<SurfaceNormal> normals(
        40, SurfaceNormal{Eigen::Vector3d(0.0, 0.1, 1.0).normalized(), 0.0, 0});
    const WallYaw yaw = yaw_from_wall_normals(normals, AttitudeParams{});
    CHECK_FALSE(yaw.valid);
    CHECK_THAT(yaw.reason, Catch::Contains("floor or ceiling, not walls"));
  }
}

TEST_CASE("normals of a plane across the tunnel do not turn the yaw", "[attitude]") {
  // A gate face's normals (along the axis, flipped to +x or -x by the sign of their
  // tiny y) have the lowest curvature: eq. (1) on them and the walls' would be off.
  std::vector<SurfaceNormal> normals;
  for (std::size_t i = 0; i < 40; ++i) {
    const double z = (i % 2 == 0 ? 0.7 : -0.7);
    normals.push_back({Eigen::Vector3d(0.0, std::sqrt(1.0 - z * z), z), 0.002, i});
  }
  for (std::size_t i = 0; i < 12; ++i) {
    normals.push_back({Eigen::Vector3d(i % 3 == 0 ? -1.0 : 1.0, 0.001, 0.0), 0.0005, 40 + i});
  }
  const WallYaw yaw = yaw_from_wall_normals(normals, AttitudeParams{});
  REQUIRE(yaw.valid);
  CHECK(yaw.yaw_rad == Approx(0.0).margin(1e-9));
  CHECK(yaw.normals_used == 30);
  // Too few agreeing: yaw 0 with a reason.
  std::vector<SurfaceNormal> mixed(normals.begin() + 20, normals.end());
  const WallYaw few = yaw_from_wall_normals(mixed, AttitudeParams{});
  CHECK_FALSE(few.valid);
  CHECK_THAT(few.reason, Catch::Contains("agree on one wall direction"));
}

TEST_CASE("the cross-section with a gate face, its opening or a person in the crop",
          "[attitude]") {
  struct Case {
    const char* name;
    TunnelScanSpec spec;
    bool robust;  // the plain fit fails, the consensus fit gives the circle
    std::vector<double> diameters;  // configured (0: estimated)
  };
  std::vector<Case> cases;
  {
    TunnelScanSpec spec;  // the face 1.7 m ahead, a 5 x 4.5 m opening
    spec.gates.push_back({2.45, 1.5, 5.0, 4.5});
    cases.push_back({"a gate face 1.7 m ahead", spec, true, {0.0, 13.0}});
  }
  {
    // 0.3 m into the opening of a 1.5 m thick gate. Only with the diameter known:
    // without it the opening's two sides fit a circle of their own (docs, known limits).
    TunnelScanSpec spec;
    spec.gates.push_back({0.45, 1.5, 5.0, 4.5});
    cases.push_back({"inside the gate's opening", spec, true, {13.0}});
  }
  {
    // A person 0.6 m beside the LiDAR: the plain fit's one pass of outlier rejection
    // already leaves it out.
    TunnelScanSpec spec;
    spec.people.push_back({0.2, -0.85});
    cases.push_back({"a person beside the LiDAR", spec, false, {0.0, 13.0}});
  }
  for (const Case& c : cases) {
    for (const double diameter : c.diameters) {
      INFO(c.name << ", configured diameter " << diameter);
      AttitudeParams params;
      params.tunnel_diameter_m = diameter;
      const AttitudeEstimate a = estimate(make_tunnel_scan(c.spec), params);
      INFO(a.cross_section.reason);
      REQUIRE(a.cross_section.valid);
      CHECK(a.cross_section.robust == c.robust);
      CHECK(a.cross_section.centre_y_m == Approx(0.0).margin(0.03));
      CHECK(a.cross_section.centre_z_m == Approx(6.5 - 1.2).margin(0.03));
      CHECK(a.cross_section.radius_m == Approx(6.5).margin(0.03));
      CHECK(a.cross_section.points < a.cross_section.crop_points);
      REQUIRE(a.yaw.valid);
      CHECK(a.yaw.yaw_rad == Approx(0.0).margin(kYawToleranceRad));
    }
  }
}

TEST_CASE("a clean tunnel needs no consensus fit", "[attitude]") {
  const AttitudeEstimate a = estimate(make_tunnel_scan(TunnelScanSpec{}));
  REQUIRE(a.cross_section.valid);
  CHECK_FALSE(a.cross_section.robust);
  CHECK(a.cross_section.crop_inliers.empty());
}

TEST_CASE("a configured diameter is used as given", "[attitude]") {
  AttitudeParams params;
  params.tunnel_diameter_m = 12.0;
  const AttitudeEstimate a = estimate(make_tunnel_scan(TunnelScanSpec{}), params);
  CHECK(a.tunnel_diameter_m == 12.0);
  CHECK_FALSE(a.diameter_estimated);
  CHECK(a.cross_section.radius_m == Approx(6.5).margin(0.02));  // still fitted, for the axis height
}

}  // namespace
}  // namespace flisp::ugv
