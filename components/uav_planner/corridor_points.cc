#include "components/uav_planner/corridor_points.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "components/uav_planner/float_lanes.h"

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
// The pass asks for the cloud this far ahead of the point it reads: with the
// hardware prefetcher alone it waits for memory about a quarter of the time
// (the upward half of a synthetic 64 x 1024 sweep not in cache: 0.064 ms, with
// this 0.047 ms; 4 KB ahead 0.050 ms, 12 KB 0.046 ms).
constexpr std::size_t kStreamAheadBytes = 8192;
constexpr std::size_t kCacheLine = 64;
// Samples nearer than this say little about the direction (beam origin offset).
constexpr float kMinSampleRange = 0.5f;

// Float rounding of a point's level coordinates (about 1e-5 m within 100 m of the
// LiDAR) many times over: the chord box is widened by this, so that it never
// rejects a point the exact test would keep.
constexpr float kBoxMarginM = 0.01f;

// The header's per-point test, four points at a time. Most points fail the height
// band or the chord box (PathGrid::chord_box() widened by the largest horizontal
// reach, lateral + corridor radius), four comparisons each; the rest have their
// grid cell looked up, and those in a cell within reach take the exact test, in
// the same float operations as the point-by-point definition.
class CorridorTest {
 public:
  CorridorTest(const PathGrid& grid, const Eigen::Vector3d& up, const CorridorReach& reach)
      : grid_(grid), up_(up.cast<float>()), e1_(grid.e1().cast<float>()),
        e2_(grid.e2().cast<float>()), along_(grid.chord_box().along.cast<float>()),
        across_(grid.chord_box().across.cast<float>()),
        band_lo_(static_cast<float>(reach.uav_u_min)), band_hi_(static_cast<float>(reach.uav_u_max)),
        radius_(static_cast<float>(reach.corridor_radius_m)),
        lateral_(static_cast<float>(reach.lateral_reach_m)), lo_(band_lo_ - radius_),
        hi_(band_hi_ + radius_) {
    const PathGrid::ChordBox& box = grid.chord_box();
    const double widen = reach.lateral_reach_m + reach.corridor_radius_m + kBoxMarginM;
    along_lo_ = static_cast<float>(box.along_lo - widen);
    along_hi_ = static_cast<float>(box.along_hi + widen);
    across_lo_ = static_cast<float>(box.across_lo - widen);
    across_hi_ = static_cast<float>(box.across_hi + widen);
  }

  /// The lowest height along up a kept point can have.
  float lowest() const { return lo_; }

  /// Tests the four points of x, y, z whose lanes are set in `active`, appends
  /// those kept to `out` in lane order and counts the non-finite ones in
  /// `non_finite` (one count per lane).
  void visit(lanes::Floats x, lanes::Floats y, lanes::Floats z, lanes::Mask active,
             std::vector<CorridorPoint>& out, lanes::Mask& non_finite) const {
    // The sums grouped as Eigen's 3-vector dot() groups them.
    const lanes::Floats u = x * up_.x() + (y * up_.y() + z * up_.z());
    // u - u is NaN exactly when u is not finite (a non-finite coordinate, or overflow).
    const lanes::Floats gap = u - u;
    non_finite -= (gap != gap) & active;
    const lanes::Floats along = x * along_.x() + (y * along_.y() + z * along_.z());
    const lanes::Floats across = x * across_.x() + (y * across_.y() + z * across_.z());
    const lanes::Mask candidate = active & (u >= lo_) & (u <= hi_) & (along >= along_lo_) &
                                  (along <= along_hi_) & (across >= across_lo_) & (across <= across_hi_);
    if (!lanes::none(candidate)) keep_near(x, y, z, u, candidate, out);
  }

 private:
  // The grid lookup and, for the lanes in a cell within reach, the exact test:
  // kept when the horizontal distance to the cell's segment is at most lateral +
  // sqrt(radius^2 - dz^2), dz the height gap to the UAV's band.
  void keep_near(lanes::Floats x, lanes::Floats y, lanes::Floats z, lanes::Floats u,
                 lanes::Mask candidate, std::vector<CorridorPoint>& out) const {
    const lanes::Floats a = x * e1_.x() + (y * e1_.y() + z * e1_.z());
    const lanes::Floats b = x * e2_.x() + (y * e2_.y() + z * e2_.z());
    const lanes::Mask segment = grid_.segments_in_reach(a, b, candidate);
    if (lanes::none(segment >= 0)) return;
    for (std::size_t k = 0; k < lanes::kCount; ++k) {
      if (segment[k] < 0) continue;
      const float dz = u[k] < band_lo_ ? band_lo_ - u[k] : (u[k] > band_hi_ ? u[k] - band_hi_ : 0.0f);
      const float beside = std::sqrt(std::max(0.0f, radius_ * radius_ - dz * dz));
      if (grid_.horizontal_distance(segment[k], a[k], b[k]) <= lateral_ + beside) {
        out.push_back({Eigen::Vector3f(x[k], y[k], z[k]), segment[k]});
      }
    }
  }

  const PathGrid& grid_;
  Eigen::Vector3f up_, e1_, e2_, along_, across_;
  float band_lo_, band_hi_, radius_, lateral_, lo_, hi_;
  float along_lo_ = 0.0f, along_hi_ = 0.0f, across_lo_ = 0.0f, across_hi_ = 0.0f;
};

// Streams one row: `blocks` blocks of four points, then the rest of the row one
// point a lane (the last group padded with inactive lanes). Returns its
// non-finite points. kConsecutive: x, y, z are consecutive floats (x + 4 = y,
// x + 8 = z), read with one 16-byte load a point in the blocks; the caller
// guarantees that the 4 bytes after each of their z is inside the buffer.
template <bool kConsecutive>
std::size_t scan_row(const ugv::CloudView& cloud, std::size_t row, std::size_t blocks,
                     const CorridorTest& test, std::vector<CorridorPoint>& out) {
  const std::size_t offset = row * cloud.row_step_bytes;
  const std::uint8_t* px = cloud.x + offset;
  const std::uint8_t* py = cloud.y + offset;
  const std::uint8_t* pz = cloud.z + offset;
  const std::size_t step = cloud.point_step_bytes;
  const std::size_t block_step = lanes::kCount * step;
  const lanes::Mask all = lanes::Mask{} - 1;
  lanes::Mask non_finite{};
  for (std::size_t k = 0; k < blocks; ++k, px += block_step, py += block_step, pz += block_step) {
    lanes::Floats x, y, z;
    for (std::size_t line = 0; line < block_step; line += kCacheLine) {
      __builtin_prefetch(px + kStreamAheadBytes + line);
      if constexpr (!kConsecutive) {
        __builtin_prefetch(py + kStreamAheadBytes + line);
        __builtin_prefetch(pz + kStreamAheadBytes + line);
      }
    }
    if constexpr (kConsecutive) {
      lanes::load_xyz_consecutive(px, step, x, y, z);
    } else {
      x = lanes::load_strided(px, step);
      y = lanes::load_strided(py, step);
      z = lanes::load_strided(pz, step);
    }
    test.visit(x, y, z, all, out, non_finite);
  }
  for (std::size_t c = blocks * lanes::kCount; c < cloud.cols;) {
    lanes::Floats x{}, y{}, z{};
    lanes::Mask active{};
    for (std::size_t k = 0; k < lanes::kCount && c < cloud.cols; ++k, ++c, px += step, py += step, pz += step) {
      x[k] = lanes::load_float(px);
      y[k] = lanes::load_float(py);
      z[k] = lanes::load_float(pz);
      active[k] = -1;
    }
    test.visit(x, y, z, active, out, non_finite);
  }
  return static_cast<std::size_t>(non_finite[0] + non_finite[1] + non_finite[2] + non_finite[3]);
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
  const CorridorTest test(grid, up, reach);
  CorridorScan scan;
  // A kept point p has u = p.up >= lowest > 0 and lies within the grid, so its
  // horizontal distance is at most D: its direction's component along up is at
  // least lowest / sqrt(lowest^2 + D^2). A beam whose directions all stay below
  // that cannot hold a kept point (rows of an organized scan are beams).
  const double lowest = test.lowest();
  const bool can_cull = cull_rows && cloud.is_grid() && lowest > 0.0;
  const double d = grid.max_level_distance();
  const double min_up = can_cull ? lowest / std::sqrt(lowest * lowest + d * d) : 0.0;
  // Interleaved x, y, z (most drivers' layout) load a point at a time. The
  // 16-byte load reads past z into the point's next field or the next point, so
  // the cloud's very last block is read point by point.
  const bool consecutive = cloud.y == cloud.x + sizeof(float) && cloud.z == cloud.x + 2 * sizeof(float) &&
                           cloud.point_step_bytes >= 4 * sizeof(float);
  const std::size_t blocks = cloud.cols / lanes::kCount;
  for (std::size_t r = 0; r < cloud.rows; ++r) {
    if (can_cull) {
      const std::optional<ElevationRange> elevation = sample_row_elevation(cloud, r);
      if (elevation && max_up_component(*elevation, up) < min_up) {
        ++scan.rows_skipped;
        continue;
      }
    }
    if (consecutive) {
      const bool last = r + 1 == cloud.rows;
      scan.non_finite += scan_row<true>(cloud, r, last && blocks > 0 ? blocks - 1 : blocks, test, out);
    } else {
      scan.non_finite += scan_row<false>(cloud, r, blocks, test, out);
    }
  }
  return scan;
}

}  // namespace flisp::uav
