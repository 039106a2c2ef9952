#include "components/ugv_planner/firefly_avoidance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "components/ugv_planner/counter_random.h"
#include "components/ugv_planner/param_check.h"

namespace flisp::ugv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kMaxFireflies = 64;  // brighter-than sets are 64-bit masks
constexpr std::size_t kLanes = 4;          // update chains interleaved

// exp(-x) for x >= 0 from a table with linear interpolation: eq. (20)'s attraction
// beta0 exp(-gamma r^2) is evaluated for every move (up to N^2 T = 200 000 per
// cluster), and glibc's exp was half of Algorithm 2's time. Relative error below
// 1e-5 (the interpolation error (dx)^2 / 8 with dx = kMaxX / kSize); beyond kMaxX
// (e^-32 ~ 1e-14) the attraction is 0.
class NegativeExp {
 public:
  NegativeExp() {
    for (std::size_t k = 0; k <= kSize; ++k) table_[k] = std::exp(-static_cast<double>(k) * kStep);
  }
  double operator()(double x) const {
    if (!(x < kMaxX)) return 0.0;
    const double u = x * (1.0 / kStep);
    const auto k = static_cast<std::size_t>(u);
    const double f = u - static_cast<double>(k);
    return table_[k] + f * (table_[k + 1] - table_[k]);
  }

 private:
  static constexpr std::size_t kSize = 8192;
  static constexpr double kMaxX = 32.0;
  static constexpr double kStep = kMaxX / kSize;
  std::array<double, kSize + 1> table_{};
};

const NegativeExp& negative_exp() {
  static const NegativeExp table;
  return table;
}

}  // namespace

std::string FireflyParams::validate() const {
  constexpr ParamCheck::LowEnd open = ParamCheck::open_low;
  ParamCheck check("firefly");
  check.count("fireflies", fireflies, 2, kMaxFireflies);
  check.count("iterations", iterations, 1, 100000);
  check.range("alpha0", alpha0, 0.0, 10.0);
  check.range("alpha_decay", alpha_decay, 0.0, 1.0, "", open);
  check.range("random_step_fraction", random_step_fraction, 0.0, 10.0);
  check.range("beta0", beta0, 0.0, 100.0, "", open);
  check.range("gamma_per_m2", gamma_per_m2, 0.0, 1000.0, "1/m^2");
  check.range("init_jitter_fraction", init_jitter_fraction, 0.0, 1.0);
  check.range("vehicle_width_m", vehicle_width_m, 0.0, 20.0, "m", open);
  check.range("safety_margin_m", safety_margin_m, 0.0, 10.0, "m");
  check.range("max_inclination", max_inclination, 0.0, 1.0, "", open);
  check.range("tilt_weight", tilt_weight, 0.0, 1000.0);
  check.range("centre_weight_per_m", centre_weight_per_m, 0.0, 1000.0, "1/m");
  check.range("negative_clearance_factor", negative_clearance_factor, 1.0, 1000.0);
  check.range("convergence_tolerance", convergence_tolerance, 0.0, 10.0);
  return check.message();
}

const char* to_string(FireflyStop stop) {
  switch (stop) {
    case FireflyStop::converged:
      return "converged";
    case FireflyStop::fixed_point:
      return "fixed_point";
    case FireflyStop::iteration_limit:
      return "iteration_limit";
    case FireflyStop::no_interval:
      return "no_interval";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------
// LateralCost: eq. (17)-(19).

LateralCost::LateralCost(std::vector<double> obstacle_offsets_m, double radius_m,
                         const FireflyParams& params)
    : offsets_m_(std::move(obstacle_offsets_m)),
      radius_m_(radius_m),
      required_m_(params.required_clearance_m()),
      tilt_weight_(params.tilt_weight),
      centre_weight_(params.centre_weight_per_m),
      negative_factor_(params.negative_clearance_factor) {
  offsets_m_.erase(std::remove_if(offsets_m_.begin(), offsets_m_.end(),
                                  [](double y) { return !std::isfinite(y); }),
                   offsets_m_.end());
  std::sort(offsets_m_.begin(), offsets_m_.end());
  if (std::isfinite(radius_m) && radius_m > 0.0) {
    const double bounds_m = radius_m - required_m_;                // Eq. (17): y_max = -y_min
    const double inclination_m = params.max_inclination * radius_m;  // Eq. (18)
    const double limit = std::min(bounds_m, inclination_m);
    if (std::isfinite(limit) && limit > 0.0) limit_m_ = limit;
  }
}

double LateralCost::clearance_m(double y) const {
  if (offsets_m_.empty()) return kInf;
  const auto it = std::lower_bound(offsets_m_.begin(), offsets_m_.end(), y);
  double d = kInf;
  if (it != offsets_m_.end()) d = *it - y;
  if (it != offsets_m_.begin()) d = std::min(d, y - *(it - 1));
  return d;
}

double LateralCost::tilt_weight(double y) const {
  const double xi = std::abs(y) / limit_m_;
  const double room = 1.0 - xi * xi;
  return room > 0.0 ? tilt_weight_ / room : kInf;  // the soft barrier
}

double LateralCost::penalty(double z) const {
  const double xi = z / limit_m_;
  const double room = 1.0 - xi * xi;
  if (!(room > 0.0)) return kInf;
  const double t = z / radius_m_;
  return tilt_weight_ / room * t * t + centre_weight_ * z;
}

double LateralCost::penalty_slope(double z) const {
  // d/dz [w z^2 / (R^2 (1 - z^2 / L^2))] = 2 w z / (R^2 (1 - z^2 / L^2)^2).
  const double xi = z / limit_m_;
  const double room = 1.0 - xi * xi;
  if (!(room > 0.0)) return kInf;
  return 2.0 * tilt_weight_ * z / (radius_m_ * radius_m_ * room * room) + centre_weight_;
}

double LateralCost::brightness(double y) const {
  const double z = std::abs(y);
  if (!(z < limit_m_)) return -kInf;
  // Eq. (19): d_obstacle, negative values scaled; 0 without obstacle points.
  double d = offsets_m_.empty() ? 0.0 : clearance_m(y) - required_m_;
  if (d < 0.0) d *= negative_factor_;
  return d - penalty(z);
}

void LateralCost::maximise_piece(double a, double b, double slope, LateralOptimum& best) const {
  // I(y) = D(a) + slope (y - a) - P(|y|) on [a, b], which does not straddle 0: concave.
  // Its maximum is where P'(|y|) = slope (y >= 0) or -slope (y <= 0), clamped to [a, b].
  const bool right = a >= 0.0;
  const double target = right ? slope : -slope;
  double z = 0.0;
  if (target > centre_weight_) {  // P' rises from w_center at 0 to +inf at L: bisect
    double lo = 0.0, hi = limit_m_;
    for (int k = 0; k < 60 && hi - lo > 1e-12; ++k) {
      const double mid = 0.5 * (lo + hi);
      (penalty_slope(mid) < target ? lo : hi) = mid;
    }
    z = 0.5 * (lo + hi);
  }
  const double candidates[3] = {std::clamp(right ? z : -z, a, b), a, b};
  for (const double y : candidates) {
    const double value = brightness(y);
    if (!best.found || value > best.brightness) {
      best.found = true;
      best.y_m = y;
      best.brightness = value;
    }
  }
}

void LateralCost::maximise_in_gap(std::size_t k, double a, double b, LateralOptimum& best) const {
  const std::size_t m = offsets_m_.size();
  const double left = k > 0 ? offsets_m_[k - 1] : -kInf;
  const double right = k < m ? offsets_m_[k] : kInf;
  const auto clearance_in_gap = [&](double y) { return std::min(y - left, right - y); };
  const auto shaped = [&](double d) { return d < 0.0 ? negative_factor_ * d : d; };
  double peak = 0.0;  // where the clearance peaks in [a, b]
  if (m > 0) {
    if (k == 0)
      peak = a;
    else if (k == m)
      peak = b;
    else
      peak = std::clamp(0.5 * (left + right), a, b);
  }
  const double best_d = m > 0 ? shaped(clearance_in_gap(peak) - required_m_) : 0.0;
  const double least_z = (a <= 0.0 && b >= 0.0) ? 0.0 : std::min(std::abs(a), std::abs(b));
  if (best.found && best_d - penalty(least_z) <= best.brightness) return;  // cannot win

  // Breakpoints of D and of the penalty inside (a, b).
  std::array<double, 6> cuts{};
  std::size_t n = 0;
  cuts[n++] = a;
  const double inner[4] = {0.0, 0.5 * (left + right), left + required_m_, right - required_m_};
  for (const double c : inner)
    if (std::isfinite(c) && c > a && c < b) cuts[n++] = c;
  cuts[n++] = b;
  for (std::size_t i = 1; i < n; ++i)  // insertion sort of at most 6 values
    for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double p = cuts[i], q = cuts[i + 1];
    double slope = 0.0;
    if (m > 0) {
      const double mid = 0.5 * (p + q);
      const double to_left = mid - left, to_right = right - mid;
      const double clearance_slope = to_left < to_right ? 1.0 : -1.0;
      const double d = std::min(to_left, to_right) - required_m_;
      slope = clearance_slope * (d < 0.0 ? negative_factor_ : 1.0);
    }
    maximise_piece(p, q, slope, best);
  }
}

LateralOptimum LateralCost::global_maximum() const {
  LateralOptimum best;
  if (!has_interval()) return best;
  const std::size_t m = offsets_m_.size();
  for (std::size_t k = 0; k <= m; ++k) {
    const double a = std::max(k > 0 ? offsets_m_[k - 1] : -kInf, -limit_m_);
    const double b = std::min(k < m ? offsets_m_[k] : kInf, limit_m_);
    if (a <= b) maximise_in_gap(k, a, b, best);
  }
  if (best.found) best.clearance_m = clearance_m(best.y_m);
  return best;
}

LateralOptimum LateralCost::best_clear_position() const {
  LateralOptimum best;
  if (!has_interval()) return best;
  const std::size_t m = offsets_m_.size();
  for (std::size_t k = 0; k <= m; ++k) {
    const double a = std::max(k > 0 ? offsets_m_[k - 1] + required_m_ : -kInf, -limit_m_);
    const double b = std::min(k < m ? offsets_m_[k] - required_m_ : kInf, limit_m_);
    if (a <= b) maximise_in_gap(k, a, b, best);
  }
  if (best.found) best.clearance_m = clearance_m(best.y_m);
  return best;
}

LateralOptimum LateralCost::widest_gap() const {
  LateralOptimum best;
  if (!has_interval()) return best;
  const auto consider = [&](double y) {
    const double c = clearance_m(y);
    if (!best.found || c > best.clearance_m || (c == best.clearance_m && std::abs(y) < std::abs(best.y_m))) {
      best.found = true;
      best.y_m = y;
      best.clearance_m = c;
    }
  };
  consider(0.0);
  consider(-limit_m_);
  consider(limit_m_);
  for (std::size_t k = 0; k + 1 < offsets_m_.size(); ++k) {
    const double mid = 0.5 * (offsets_m_[k] + offsets_m_[k + 1]);
    if (mid > -limit_m_ && mid < limit_m_) consider(mid);
  }
  best.brightness = brightness(best.y_m);
  return best;
}

// ---------------------------------------------------------------------------------
// Algorithm 2.

FireflyResult run_firefly(const LateralCost& cost, const FireflyParams& params) {
  FireflyResult result;
  if (!cost.has_interval() || !params.validate().empty()) return result;
  const std::size_t n = params.fireflies;
  const double lo = cost.lower_m(), hi = cost.upper_m();
  const double span = hi - lo;  // y_max - y_min of eq. (20)
  const double step = params.random_step_fraction * span;
  const std::uint64_t seed = params.seed;
  const NegativeExp& exp_neg = negative_exp();
  const LateralOptimum maximum = cost.global_maximum();
  result.maximum_brightness = maximum.brightness;
  const double good_enough = maximum.brightness - params.convergence_tolerance;

  std::array<double, kMaxFireflies> y{}, start{}, light{};
  std::array<std::uint64_t, kMaxFireflies> brighter{};
  std::array<std::size_t, kMaxFireflies> order{};
  for (std::size_t i = 0; i < n; ++i) {  // evenly across [y_min, y_max], with jitter
    const double even = lo + span * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    const double jitter = params.init_jitter_fraction * span * (unit_random(seed, i) - 0.5);
    y[i] = std::clamp(even + jitter, lo, hi);
  }

  const auto measure = [&]() {  // Alg. 2 line 5; returns the brightest firefly
    std::size_t b = 0;
    for (std::size_t i = 0; i < n; ++i) {
      light[i] = cost.brightness(y[i]);  // Eq. (19)
      if (light[i] > light[b]) b = i;
    }
    return b;
  };

  double alpha = params.alpha0;
  result.stop = FireflyStop::iteration_limit;
  std::size_t brightest = measure();
  for (std::size_t t = 0; t < params.iterations; ++t) {
    if (params.convergence_tolerance > 0.0 && light[brightest] >= good_enough) {
      result.stop = FireflyStop::converged;
      break;
    }
    // Brighter-than sets: one sort by brightness, then prefix masks (ties are not brighter).
    std::iota(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), std::size_t{0});
    std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n),
              [&](std::size_t a, std::size_t b) { return light[a] > light[b]; });
    std::uint64_t above = 0;
    for (std::size_t r = 0; r < n;) {
      std::size_t e = r;
      std::uint64_t group = 0;
      while (e < n && light[order[e]] == light[order[r]]) group |= std::uint64_t{1} << order[e++];
      for (std::size_t q = r; q < e; ++q) brighter[order[q]] = above;
      above |= group;
      r = e;
    }

    start = y;  // y_j^(t) of eq. (20)
    std::size_t moves = 0;
    const std::uint64_t base = n + t * n * n;  // random-number counter of move (t, i, j)
    for (std::size_t i0 = 0; i0 < n; i0 += kLanes) {
      std::array<std::uint64_t, kLanes> mask{};
      std::array<double, kLanes> yi{};
      for (std::size_t k = 0; k < kLanes && i0 + k < n; ++k) {
        mask[k] = brighter[i0 + k];
        yi[k] = start[i0 + k];
      }
      while ((mask[0] | mask[1] | mask[2] | mask[3]) != 0) {
        for (std::size_t k = 0; k < kLanes; ++k) {
          if (mask[k] == 0) continue;
          const auto j = static_cast<std::size_t>(__builtin_ctzll(mask[k]));
          mask[k] &= mask[k] - 1;
          const double r = start[j] - yi[k];
          const double attraction = params.beta0 * exp_neg(params.gamma_per_m2 * r * r);
          const double u = unit_random(seed, base + (i0 + k) * n + j) - 0.5;
          // Eq. (20), then eq. (17)-(18): clamp to [y_min, y_max] within the inclination limit.
          yi[k] = std::clamp(yi[k] + attraction * r + alpha * u * step, lo, hi);
          ++moves;
        }
      }
      for (std::size_t k = 0; k < kLanes && i0 + k < n; ++k) y[i0 + k] = yi[k];
    }
    result.moves += moves;
    result.iterations = t + 1;
    alpha *= params.alpha_decay;
    if (moves == 0) {  // nothing moved: every later iteration is this one again
      result.stop = FireflyStop::fixed_point;
      break;
    }
    brightest = measure();
  }
  result.best.found = true;
  result.best.y_m = y[brightest];
  result.best.brightness = light[brightest];
  result.best.clearance_m = cost.clearance_m(y[brightest]);
  return result;
}

}  // namespace flisp::ugv
