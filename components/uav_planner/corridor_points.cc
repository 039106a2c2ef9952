#include "components/uav_planner/corridor_points.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace flisp::uav {

namespace {

// Columns sampled per row to learn its beam's elevation: 8 cache lines of a
// 768-line row (OS1-64, 48-byte points), independent loads that overlap.
constexpr std::size_t kRowSamples = 8;
// A spinning LiDAR's beam has one elevation; its points' elevations (seen from
// the LiDAR origin) still spread a little (beam origin offset, float rounding).
// Samples spreading more than this are not one beam: the row is read in full.
// It is also the margin added to the sampled elevations before culling.
constexpr float kElevationTolerance = 0.02f;  // in sin(elevation), ~1.1 deg
// Samples nearer than this say little about the direction (beam origin offset).
constexpr float kMinSampleRange = 0.5f;

// The per-point test of the header's contract, on float copies of the reach.
class CorridorTest {
 public:
  CorridorTest(const PathGrid& grid, const Eigen::Vector3d& up, const CorridorReach& reach,
               std::vector<CorridorPoint>& out)
      : grid_(grid), up_(up.cast<float>()), e1_(grid.e1().cast<float>()),
        e2_(grid.e2().cast<float>()), band_lo_(static_cast<float>(reach.uav_u_min)),
        band_hi_(static_cast<float>(reach.uav_u_max)),
        radius_(static_cast<float>(reach.corridor_radius_m)),
        lateral_(static_cast<float>(reach.lateral_reach_m)), lo_(band_lo_ - radius_),
        hi_(band_hi_ + radius_), out_(out) {}

  /// The lowest height along up a kept point can have.
  float lowest() const { return lo_; }

  void visit(const Eigen::Vector3f& p) {
    const float u = p.dot(up_);
    // A non-finite coordinate makes u non-finite (inf or NaN), which fails the band.
    if (!(u >= lo_ && u <= hi_)) {
      if (!std::isfinite(u)) ++non_finite_;
      return;
    }
    const float a = p.dot(e1_), b = p.dot(e2_);
    const int segment = grid_.segment_at(a, b);
    if (segment < 0) return;
    const float dz = u < band_lo_ ? band_lo_ - u : (u > band_hi_ ? u - band_hi_ : 0.0f);
    const float beside = std::sqrt(std::max(0.0f, radius_ * radius_ - dz * dz));
    if (grid_.horizontal_distance(segment, a, b) <= lateral_ + beside) out_.push_back({p, segment});
  }

  std::size_t non_finite() const { return non_finite_; }

 private:
  const PathGrid& grid_;
  Eigen::Vector3f up_, e1_, e2_;
  float band_lo_, band_hi_, radius_, lateral_, lo_, hi_;
  std::vector<CorridorPoint>& out_;
  std::size_t non_finite_ = 0;
};

// Streams one row: x, y, z read at fixed offsets with the point stride.
void scan_row(const ugv::CloudView& cloud, std::size_t row, CorridorTest& test) {
  const std::size_t offset = row * cloud.row_step_bytes;
  const std::uint8_t* px = cloud.x + offset;
  const std::uint8_t* py = cloud.y + offset;
  const std::uint8_t* pz = cloud.z + offset;
  const std::size_t step = cloud.point_step_bytes;
  for (std::size_t c = 0; c < cloud.cols; ++c, px += step, py += step, pz += step) {
    float v[3];
    std::memcpy(&v[0], px, sizeof(float));
    std::memcpy(&v[1], py, sizeof(float));
    std::memcpy(&v[2], pz, sizeof(float));
    test.visit(Eigen::Vector3f(v[0], v[1], v[2]));
  }
}

}  // namespace

std::optional<ElevationRange> sample_row_elevation(const ugv::CloudView& cloud, std::size_t row) {
  float lo = 2.0f, hi = -2.0f;
  std::size_t valid = 0;
  for (std::size_t k = 0; k < kRowSamples; ++k) {
    const std::size_t col = (2 * k + 1) * cloud.cols / (2 * kRowSamples);
    const Eigen::Vector3f p = cloud.at(row, col);
    const float range = p.norm();
    if (!std::isfinite(range) || range < kMinSampleRange) continue;
    const float s = p.z() / range;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    ++valid;
  }
  // One sample could be a stray; samples that disagree are not one beam.
  if (valid < 2 || hi - lo > kElevationTolerance) return std::nullopt;
  return ElevationRange{std::max(-1.0f, lo - kElevationTolerance),
                        std::min(1.0f, hi + kElevationTolerance)};
}

double max_up_component(const ElevationRange& elevation, const Eigen::Vector3d& up) {
  // A beam of elevation phi turning through every azimuth has directions
  // (cos phi cos t, cos phi sin t, sin phi); their largest component along the
  // unit `up` is cos(phi - psi), psi = up's own elevation. Over an elevation
  // interval the best phi is psi clamped into it.
  const double psi = std::atan2(up.z(), std::hypot(up.x(), up.y()));
  const double phi = std::clamp(psi, std::asin(static_cast<double>(elevation.sin_lo)),
                                std::asin(static_cast<double>(elevation.sin_hi)));
  return std::cos(phi - psi);
}

CorridorScan gather_corridor_points(const ugv::CloudView& cloud, const PathGrid& grid,
                                    const Eigen::Vector3d& up, const CorridorReach& reach,
                                    std::vector<CorridorPoint>& out, bool cull_rows) {
  out.clear();
  CorridorTest test(grid, up, reach, out);
  CorridorScan scan;
  // A kept point p has u = p.up >= lowest > 0 and lies within the grid, so its
  // horizontal distance is at most D: its direction's component along up is at
  // least lowest / sqrt(lowest^2 + D^2). A beam whose directions all stay below
  // that cannot hold a kept point (rows of an organized scan are beams).
  const double lowest = test.lowest();
  const bool can_cull = cull_rows && cloud.is_grid() && lowest > 0.0;
  const double d = grid.max_level_distance();
  const double min_up = can_cull ? lowest / std::sqrt(lowest * lowest + d * d) : 0.0;
  for (std::size_t r = 0; r < cloud.rows; ++r) {
    if (can_cull) {
      const std::optional<ElevationRange> elevation = sample_row_elevation(cloud, r);
      if (elevation && max_up_component(*elevation, up) < min_up) {
        ++scan.rows_skipped;
        continue;
      }
    }
    scan_row(cloud, r, test);
  }
  scan.non_finite = test.non_finite();
  return scan;
}

}  // namespace flisp::uav
