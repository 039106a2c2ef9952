#include "components/ugv_planner/floor_projection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <utility>

#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinPathDxM = 1e-6;
constexpr double kUnitQuaternionTolerance = 1e-6;

// One station's measurement: the floor-layer mean z at along-path position
// (index + fraction) * spacing, i.e. between stations index and index + 1.
struct Observation {
  std::size_t index = 0;
  double fraction = 0.0;
  double z_m = 0.0;
  double predicted(const std::vector<double>& z) const {
    return (1.0 - fraction) * z[index] + fraction * z[index + 1];
  }
};

// Minimises sum_k w_k (z(s_k) - m_k)^2 + lambda sum_i (z_{i-1} - 2 z_i + z_{i+1})^2,
// z(s) linear between stations (so a linear floor is reproduced exactly wherever its
// returns fall in a bucket), by a banded (bandwidth 2) Cholesky factorisation in O(n).
// False when the system is not positive definite (fewer than two distinct weighted
// observation positions).
bool whittaker_smooth(std::size_t n, const std::vector<Observation>& observations,
                      const std::vector<double>& w, const std::vector<double>& lambda,
                      std::vector<double>* z) {
  // a[i][d] = A(i, i + d), d = 0, 1, 2.
  std::vector<std::array<double, 3>> a(n, {0.0, 0.0, 0.0});
  std::vector<double> b(n, 0.0);
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (w[k] <= 0.0) continue;
    const Observation& o = observations[k];
    const double c0 = 1.0 - o.fraction, c1 = o.fraction;
    a[o.index][0] += w[k] * c0 * c0;
    a[o.index][1] += w[k] * c0 * c1;
    a[o.index + 1][0] += w[k] * c1 * c1;
    b[o.index] += w[k] * c0 * o.z_m;
    b[o.index + 1] += w[k] * c1 * o.z_m;
  }
  static constexpr std::array<double, 3> kSecondDifference = {1.0, -2.0, 1.0};
  for (std::size_t r = 0; r + 2 < n; ++r) {
    for (std::size_t p = 0; p < 3; ++p) {
      for (std::size_t q = p; q < 3; ++q) {
        a[r + p][q - p] += lambda[r] * kSecondDifference[p] * kSecondDifference[q];
      }
    }
  }
  // l[i][d] = L(i, i - d).
  std::vector<std::array<double, 3>> l(n, {0.0, 0.0, 0.0});
  for (std::size_t j = 0; j < n; ++j) {
    double d = a[j][0];
    for (std::size_t k = 1; k <= 2 && k <= j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > 1e-12 * (1.0 + a[j][0]))) return false;
    l[j][0] = std::sqrt(d);
    for (std::size_t i = j + 1; i <= j + 2 && i < n; ++i) {
      double v = a[j][i - j];
      // sum over k < j of L(i, k) L(j, k), k >= i - 2.
      for (std::size_t k = (i >= 2 ? i - 2 : 0); k < j; ++k) v -= l[i][i - k] * l[j][j - k];
      l[i][i - j] = v / l[j][0];
    }
  }
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    double v = b[i];
    if (i >= 1) v -= l[i][1] * y[i - 1];
    if (i >= 2) v -= l[i][2] * y[i - 2];
    y[i] = v / l[i][0];
  }
  z->assign(n, 0.0);
  for (std::size_t ii = n; ii-- > 0;) {
    double v = y[ii];
    if (ii + 1 < n) v -= l[ii + 1][1] * (*z)[ii + 1];
    if (ii + 2 < n) v -= l[ii + 2][2] * (*z)[ii + 2];
    (*z)[ii] = v / l[ii][0];
  }
  return true;
}

// The path as segments in x: y = y_k + slope_k (x - x_k), arc length s = s_k +
// stretch_k (x - x_k), stretch_k = sqrt(1 + slope_k^2).
struct PathSegments {
  std::vector<double> x, y, slope, stretch, s;
  double length_m = 0.0;

  explicit PathSegments(const std::vector<Eigen::Vector2d>& path) {
    const std::size_t n = path.size();
    for (const auto& p : path) {
      x.push_back(p.x());
      y.push_back(p.y());
    }
    s.push_back(0.0);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double b = (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
      slope.push_back(b);
      stretch.push_back(std::sqrt(1.0 + b * b));
      s.push_back(s.back() + stretch.back() * (x[k + 1] - x[k]));
    }
    length_m = s.back();
  }

  // The point at arc length s_m (the last segment extended beyond the end).
  Eigen::Vector2d at_s(double s_m) const {
    std::size_t k = 0;
    while (k + 2 < x.size() && s[k + 1] <= s_m) ++k;
    const double dx = (s_m - s[k]) / stretch[k];
    return {x[k] + dx, y[k] + slope[k] * dx};
  }
};

std::string path_problem(const std::vector<Eigen::Vector2d>& path) {
  std::ostringstream out;
  if (path.size() < 2) {
    out << "floor projection needs a path of at least 2 points, got " << path.size();
    return out.str();
  }
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k].allFinite()) {
      out << "floor projection: path point " << k << " (" << path[k].x() << ", " << path[k].y()
          << ") is not finite";
      return out.str();
    }
    if (k > 0 && !(path[k].x() - path[k - 1].x() > kMinPathDxM)) {
      out << "floor projection: path x must increase strictly, but point " << k << " has x = "
          << path[k].x() << " m after x = " << path[k - 1].x() << " m; order the path away from "
          << "the vehicle in the tunnel-aligned frame";
      return out.str();
    }
  }
  return "";
}

}  // namespace

std::string FloorProjectionParams::validate() const {
  constexpr ParamCheck::LowEnd open = ParamCheck::open_low;
  ParamCheck check("floor_projection");
  check.range("station_spacing_m", station_spacing_m, 0.0, 10.0, "m", open);
  check.range("band_half_width_m", band_half_width_m, 0.0, 10.0, "m", open);
  check.range("max_floor_height_m", max_floor_height_m, -100.0, 100.0, "m");
  check.range("max_floor_grade", max_floor_grade, 0.0, 1.0);
  check.range("low_quantile", low_quantile, 0.0, 1.0);
  check.range("floor_layer_m", floor_layer_m, 0.0, 5.0, "m");
  check.count("min_points_per_station", min_points_per_station, 1, 100000);
  check.range("min_floor_layer_fraction", min_floor_layer_fraction, 0.0, 1.0);
  check.range("smoothing_length_m", smoothing_length_m, 0.0, 1000.0, "m", open);
  check.range("smoothing_length_per_range", smoothing_length_per_range, 0.0, 10.0);
  check.range("huber_threshold_m", huber_threshold_m, 0.0, 10.0, "m", open);
  check.range("max_residual_above_m", max_residual_above_m, 0.0, 100.0, "m", open);
  check.range("max_residual_below_m", max_residual_below_m, 0.0, 100.0, "m", open);
  check.count("max_iterations", max_iterations, 1, 1000);
  check.range("convergence_m", convergence_m, 0.0, 1.0, "m", open);
  check.count("full_confidence_points", full_confidence_points, 1, 100000);
  check.range("confidence_decay_length_m", confidence_decay_length_m, 0.0, 1000.0, "m", open);
  check.count("min_observed_stations", min_observed_stations, 2, 100000);
  check.range("min_observed_span_m", min_observed_span_m, 0.0, 1000.0, "m");
  check.range("max_bridge_length_m", max_bridge_length_m, 0.0, 1000.0, "m", open);
  return check.message();
}

const char* to_string(FloorProjectionStatus status) {
  switch (status) {
    case FloorProjectionStatus::ok: return "ok";
    case FloorProjectionStatus::sparse: return "sparse";
    case FloorProjectionStatus::too_little_floor: return "too_little_floor";
    case FloorProjectionStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

double FloorProfile::height_at_s_m(double s_m) const {
  const std::size_t n = stations.size();
  if (n == 0) return kNaN;
  if (n == 1) return stations[0].z_m;
  const double spacing = stations[1].s_m - stations[0].s_m;
  const double u = s_m / spacing;
  const auto i = static_cast<std::size_t>(std::clamp(std::floor(u), 0.0, static_cast<double>(n - 2)));
  const double t = u - static_cast<double>(i);
  return stations[i].z_m + t * (stations[i + 1].z_m - stations[i].z_m);
}

FloorProfile project_path_onto_floor(const CloudView& cloud,
                                     const Eigen::Quaterniond& frame_from_lidar,
                                     const std::vector<Eigen::Vector2d>& path,
                                     const FloorProjectionParams& params,
                                     const InputCheckParams& limits) {
  FloorProfile profile;
  if (std::string problem = params.validate(); !problem.empty()) {
    profile.reason = std::move(problem);
    return profile;
  }
  if (std::string problem = path_problem(path); !problem.empty()) {
    profile.reason = std::move(problem);
    return profile;
  }
  if (std::string problem = cloud.check(); !problem.empty()) {
    profile.reason = "floor projection: " + problem;
    return profile;
  }
  if (!frame_from_lidar.coeffs().allFinite() ||
      std::abs(frame_from_lidar.norm() - 1.0) > kUnitQuaternionTolerance) {
    std::ostringstream out;
    out << "floor projection: frame_from_lidar has norm " << frame_from_lidar.norm()
        << ", expected a unit quaternion";
    profile.reason = out.str();
    return profile;
  }
  if (!(limits.min_point_range_m >= 0.0 && limits.max_point_range_m > limits.min_point_range_m)) {
    std::ostringstream out;
    out << "floor projection: point range limits [" << limits.min_point_range_m << ", "
        << limits.max_point_range_m << "] m are not an interval";
    profile.reason = out.str();
    return profile;
  }

  // Stations every h metres of arc length from the first path point.
  const PathSegments segments(path);
  const double h = params.station_spacing_m;
  const std::size_t station_count =
      std::max<std::size_t>(2, static_cast<std::size_t>(std::floor(segments.length_m / h + 0.5)) + 1);
  profile.stations.resize(station_count);
  for (std::size_t i = 0; i < station_count; ++i) {
    FloorStation& station = profile.stations[i];
    station.s_m = h * static_cast<double>(i);
    const Eigen::Vector2d p = segments.at_s(station.s_m);
    station.x_m = p.x();
    station.y_m = p.y();
    station.z_m = kNaN;
    station.measured_z_m = kNaN;
    station.measured_s_m = kNaN;
  }

  // One pass over the cloud: floor candidates (station, z, s), height tested first.
  const std::size_t n = path.size();
  std::vector<float> seg_x0(n - 1), seg_y0(n - 1), seg_slope(n - 1), seg_inv_stretch(n - 1),
      seg_s0(n - 1), seg_stretch(n - 1), knot_x(n);
  for (std::size_t k = 0; k < n; ++k) knot_x[k] = static_cast<float>(segments.x[k]);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    seg_x0[k] = static_cast<float>(segments.x[k]);
    seg_y0[k] = static_cast<float>(segments.y[k]);
    seg_slope[k] = static_cast<float>(segments.slope[k]);
    seg_stretch[k] = static_cast<float>(segments.stretch[k]);
    seg_inv_stretch[k] = static_cast<float>(1.0 / segments.stretch[k]);
    seg_s0[k] = static_cast<float>(segments.s[k]);
  }
  const Eigen::Matrix3f rotation = frame_from_lidar.toRotationMatrix().cast<float>();
  const Eigen::RowVector3f row_x = rotation.row(0);
  const Eigen::RowVector3f row_y = rotation.row(1);
  const Eigen::RowVector3f row_z = rotation.row(2);
  const float min_sq = static_cast<float>(limits.min_point_range_m * limits.min_point_range_m);
  const float max_sq = static_cast<float>(limits.max_point_range_m * limits.max_point_range_m);
  const float gate_z0 = static_cast<float>(params.max_floor_height_m);
  const float gate_grade = static_cast<float>(params.max_floor_grade);
  const float gate_max = gate_z0 + gate_grade * std::max(knot_x.back(), 0.0f);
  const float first_x = knot_x.front();
  const float last_x = knot_x.back();
  const float half_width = static_cast<float>(params.band_half_width_m);
  // A bounding interval of the band in y, to drop wall points before the segment search.
  const double max_stretch = *std::max_element(segments.stretch.begin(), segments.stretch.end());
  const float band_y_min = static_cast<float>(
      *std::min_element(segments.y.begin(), segments.y.end()) - params.band_half_width_m * max_stretch);
  const float band_y_max = static_cast<float>(
      *std::max_element(segments.y.begin(), segments.y.end()) + params.band_half_width_m * max_stretch);
  const float inverse_h = static_cast<float>(1.0 / h);
  const std::uint32_t last_station = static_cast<std::uint32_t>(station_count - 1);
  struct Candidate {
    std::uint32_t station;
    float z;
    float s;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(4096);
  cloud.for_each([&](const Eigen::Vector3f& p, std::size_t) {
    const float range_sq = p.squaredNorm();
    if (!(range_sq >= min_sq && range_sq <= max_sq)) return;  // also NaN and infinite points
    const float z = row_z.dot(p);
    if (z > gate_max) return;
    const float x = row_x.dot(p);
    if (x < first_x || x > last_x || z > gate_z0 + gate_grade * std::max(x, 0.0f)) return;
    const float y = row_y.dot(p);
    if (y < band_y_min || y > band_y_max) return;
    const auto it = std::upper_bound(knot_x.begin(), knot_x.end() - 1, x);
    const std::size_t k = static_cast<std::size_t>(it - knot_x.begin()) - 1;
    const float dx = x - seg_x0[k];
    const float lateral = std::abs(y - (seg_y0[k] + seg_slope[k] * dx));
    if (lateral * seg_inv_stretch[k] > half_width) return;
    const float s = seg_s0[k] + seg_stretch[k] * dx;
    const auto i = std::min(last_station, static_cast<std::uint32_t>(s * inverse_h + 0.5f));
    candidates.push_back({i, z, s});
  });

  // Per bucket: the floor layer above the low quantile.
  std::vector<std::size_t> offsets(station_count + 1, 0);
  for (const auto& c : candidates) ++offsets[c.station + 1];
  for (std::size_t i = 0; i < station_count; ++i) offsets[i + 1] += offsets[i];
  std::vector<std::pair<float, float>> bucketed(candidates.size());  // (z, s)
  {
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& c : candidates) bucketed[fill[c.station]++] = {c.z, c.s};
  }
  std::vector<Observation> observations(station_count);
  std::vector<double> data_weight(station_count, 0.0);
  std::size_t observed_count = 0;
  for (std::size_t i = 0; i < station_count; ++i) {
    const auto begin = bucketed.begin() + static_cast<std::ptrdiff_t>(offsets[i]);
    const auto end = bucketed.begin() + static_cast<std::ptrdiff_t>(offsets[i + 1]);
    if (begin == end) continue;
    const auto count = static_cast<std::size_t>(end - begin);
    const auto rank = static_cast<std::ptrdiff_t>(
        std::floor(params.low_quantile * static_cast<double>(count - 1)));
    std::nth_element(begin, begin + rank, end);
    const double low = (begin + rank)->first;
    double sum_z = 0.0, sum_s = 0.0;
    std::size_t layer = 0;
    for (auto it = begin; it != end; ++it) {
      if (it->first >= low && it->first <= low + params.floor_layer_m) {
        sum_z += it->first;
        sum_s += it->second;
        ++layer;
      }
    }
    FloorStation& station = profile.stations[i];
    station.floor_points = layer;
    if (layer >= params.min_points_per_station &&
        static_cast<double>(layer) >= params.min_floor_layer_fraction * static_cast<double>(count)) {
      station.observed = true;
      station.measured_z_m = sum_z / static_cast<double>(layer);
      station.measured_s_m = sum_s / static_cast<double>(layer);
      const double u = station.measured_s_m / h;
      Observation& o = observations[i];
      o.index = static_cast<std::size_t>(
          std::clamp(std::floor(u), 0.0, static_cast<double>(station_count - 2)));
      o.fraction = std::clamp(u - static_cast<double>(o.index), 0.0, 1.0);
      o.z_m = station.measured_z_m;
      data_weight[i] = 1.0;
      ++observed_count;
    }
  }

  // Is there enough floor? (also after rejection, below)
  auto enough_floor = [&](const std::vector<double>& weights, std::string* why) {
    std::size_t used = 0;
    double first = 0.0, last = 0.0;
    for (std::size_t i = 0; i < station_count; ++i) {
      if (weights[i] <= 0.0) continue;
      if (used == 0) first = profile.stations[i].s_m;
      last = profile.stations[i].s_m;
      ++used;
    }
    if (used >= params.min_observed_stations && last - first >= params.min_observed_span_m) {
      return true;
    }
    std::ostringstream out;
    out << "floor projection: " << used << " of " << station_count << " stations ("
        << params.station_spacing_m << " m apart) have " << params.min_points_per_station
        << " floor returns within " << params.band_half_width_m << " m of the path"
        << (observed_count > used ? " and fit the profile" : "") << ", spanning "
        << (used > 0 ? last - first : 0.0) << " m; need " << params.min_observed_stations
        << " stations over " << params.min_observed_span_m << " m";
    *why = out.str();
    return false;
  };
  if (std::string why; !enough_floor(data_weight, &why)) {
    profile.status = FloorProjectionStatus::too_little_floor;
    profile.reason = std::move(why);
    profile.observed_stations = observed_count;
    return profile;
  }

  // Robust Whittaker smoothing: Huber IRLS, then Huber with one-sided rejection.
  // lambda of the second difference centred on station r + 1, from the smoothing
  // length there (growing with range, as the floor's returns thin out).
  std::vector<double> lambda(station_count >= 2 ? station_count - 2 : 0);
  for (std::size_t r = 0; r < lambda.size(); ++r) {
    const FloorStation& centre = profile.stations[r + 1];
    const double length = std::max(params.smoothing_length_m,
                                   params.smoothing_length_per_range * std::hypot(centre.x_m, centre.y_m));
    lambda[r] = std::pow(length / (2.0 * kPi * h), 4.0);
  }
  std::vector<double> weights = data_weight;
  std::vector<double> z;
  if (!whittaker_smooth(station_count, observations, weights, lambda, &z)) {
    profile.status = FloorProjectionStatus::too_little_floor;
    profile.reason = "floor projection: the floor returns along the path do not determine a "
                     "profile (fewer than two distinct positions)";
    return profile;
  }
  std::vector<double> z_next;
  for (int phase = 0; phase < 2; ++phase) {
    for (std::size_t iteration = 0; iteration < params.max_iterations; ++iteration) {
      for (std::size_t i = 0; i < station_count; ++i) {
        if (data_weight[i] <= 0.0) continue;
        const double r = observations[i].z_m - observations[i].predicted(z);
        double w = std::min(1.0, params.huber_threshold_m / std::max(std::abs(r), 1e-12));
        if (phase == 1 && (r > params.max_residual_above_m || r < -params.max_residual_below_m)) {
          w = 0.0;
        }
        weights[i] = w;
      }
      if (std::string why; !enough_floor(weights, &why)) {
        profile.status = FloorProjectionStatus::too_little_floor;
        profile.reason = std::move(why);
        profile.observed_stations = observed_count;
        return profile;
      }
      if (!whittaker_smooth(station_count, observations, weights, lambda, &z_next)) {
        profile.status = FloorProjectionStatus::too_little_floor;
        profile.reason = "floor projection: the floor returns along the path do not determine "
                         "a profile (fewer than two distinct positions)";
        return profile;
      }
      double change = 0.0;
      for (std::size_t i = 0; i < station_count; ++i) {
        change = std::max(change, std::abs(z_next[i] - z[i]));
      }
      z.swap(z_next);
      if (change < params.convergence_m) break;
    }
  }

  // Confidence: point count and weight where observed, decaying into gaps.
  const double decay = std::exp(-h / params.confidence_decay_length_m);
  std::vector<double> forward(station_count), backward(station_count);
  for (std::size_t i = 0; i < station_count; ++i) {
    FloorStation& station = profile.stations[i];
    station.z_m = z[i];
    station.weight = weights[i];
    const double own = weights[i] * std::min(1.0, static_cast<double>(station.floor_points) /
                                                      static_cast<double>(params.full_confidence_points));
    station.confidence = weights[i] > 0.0 ? own : 0.0;
    if (station.observed && weights[i] > 0.0) ++profile.observed_stations;
    if (station.observed && weights[i] <= 0.0) ++profile.rejected_stations;
  }
  for (std::size_t i = 0; i < station_count; ++i) {
    forward[i] = std::max(profile.stations[i].confidence, i > 0 ? forward[i - 1] * decay : 0.0);
  }
  for (std::size_t ii = station_count; ii-- > 0;) {
    backward[ii] = std::max(profile.stations[ii].confidence,
                            ii + 1 < station_count ? backward[ii + 1] * decay : 0.0);
  }
  for (std::size_t i = 0; i < station_count; ++i) {
    profile.stations[i].confidence = std::max(forward[i], backward[i]);
  }

  // Longest stretch without an observed station, the path's ends included.
  double previous_s = 0.0;
  for (const auto& station : profile.stations) {
    if (station.weight <= 0.0) continue;
    if (station.s_m - previous_s > profile.longest_bridge_m) {
      profile.longest_bridge_m = station.s_m - previous_s;
      profile.longest_bridge_start_s_m = previous_s;
    }
    previous_s = station.s_m;
  }
  if (segments.length_m - previous_s > profile.longest_bridge_m) {
    profile.longest_bridge_m = segments.length_m - previous_s;
    profile.longest_bridge_start_s_m = previous_s;
  }

  for (std::size_t k = 0; k < n; ++k) {
    profile.path_m.emplace_back(path[k].x(), path[k].y(), profile.height_at_s_m(segments.s[k]));
  }
  std::ostringstream out;
  out << "floor profile from " << profile.observed_stations << " of " << station_count
      << " stations (" << profile.rejected_stations << " rejected), longest bridge "
      << profile.longest_bridge_m << " m from s = " << profile.longest_bridge_start_s_m << " m";
  if (profile.longest_bridge_m > params.max_bridge_length_m) {
    profile.status = FloorProjectionStatus::sparse;
    out << " exceeds max_bridge_length_m = " << params.max_bridge_length_m << " m";
  } else {
    profile.status = FloorProjectionStatus::ok;
  }
  profile.reason = out.str();
  return profile;
}

}  // namespace flisp::ugv
