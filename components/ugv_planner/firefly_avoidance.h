// Stage 8 of the FLISP UGV planner, the optimiser (paper section IV-A-3, "Dynamic
// Safety and Obstacle Avoidance", eq. 17-20 and Algorithm 2 `alg:firefly_tunnel`): the
// firefly algorithm's 1D search for the lateral position that passes one cluster of
// obstacles. Plain arithmetic on a sorted list of obstacle offsets; no cloud, no frames
// (lateral_obstacles.h gathers the offsets, lateral_avoidance.h runs the stage).
//
// Lateral positions y are in metres from the tunnel axis, + left of the direction of
// travel, in the tunnel's cross-section (the paper's y).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flisp::ugv {

/// Parameters of eq. (17)-(20) and Algorithm 2 (shared/reference/flisp-parameters.md,
/// row "firefly (Alg. 2)").
struct FireflyParams {
  /// N fireflies (at most 64: the brighter-than sets are 64-bit masks), T iterations.
  std::size_t fireflies = 50;
  std::size_t iterations = 80;
  /// alpha^(0) and its geometric decay rho of eq. (20): alpha^(t+1) = rho alpha^(t).
  double alpha0 = 0.5;
  double alpha_decay = 0.95;
  /// The random step of eq. (20) is alpha^(t) rand(-0.5, 0.5) times this fraction of
  /// (y_max - y_min), the width of the searched interval. 1 = the paper; the prototype
  /// used 0.2.
  double random_step_fraction = 1.0;
  /// beta_0 and gamma of eq. (20): attraction beta_0 exp(-gamma r^2), r in metres.
  double beta0 = 2.8;
  double gamma_per_m2 = 1.5;
  /// Initial positions: evenly across [y_min, y_max] (cell centres), each moved by
  /// rand(-0.5, 0.5) times this fraction of the interval's width (prototype: 10 %).
  double init_jitter_fraction = 0.1;
  /// W_v and M_s of eq. (17) and (19). W_v: the prototype's 1.2 m, which is the
  /// vehicle's length; the paper's parameter table gives 1.2 x 0.8 x 1.0 m (L x W x H),
  /// i.e. 0.8 m wide. 1.2 m also covers the footprint of the 0.8 m wide vehicle turned
  /// by up to 22 degrees against the path (0.4 cos a + 0.6 sin a <= 0.6) in a swerve.
  double vehicle_width_m = 1.2;
  double safety_margin_m = 0.3;
  /// theta_max of eq. (18): |y| / R_pipe <= theta_max (0.35, about 20 degrees of floor
  /// inclination on a circular floor).
  double max_inclination = 0.35;
  /// w_tilt and w_center of eq. (19). w_tilt is the weight at the centre; it grows as
  /// |y| approaches the limit of eq. (17)-(18), see LateralCost::tilt_weight().
  double tilt_weight = 2.0;
  double centre_weight_per_m = 0.5;
  /// d_obstacle of eq. (19) is multiplied by this when negative (prototype: 5).
  double negative_clearance_factor = 5.0;
  /// Early stop: Algorithm 2 ends as soon as the brightest firefly is within this of the
  /// exact maximum brightness over [y_min, y_max] (LateralCost::global_maximum()); 0
  /// runs all T iterations unless the swarm reaches a fixed point. Brightness is in
  /// metres of clearance: 0.01 leaves y_best within ~2 cm of the maximiser where eq. 19
  /// has a kink (a gap's centre) and ~10 cm where its top is smooth and flat.
  double convergence_tolerance = 0.01;
  /// Seed of the random numbers; the same seed gives the same result.
  std::uint64_t seed = 1;

  /// W_v / 2 + M_s: the lateral clearance a position needs (eq. 17 and 19).
  double required_clearance_m() const { return 0.5 * vehicle_width_m + safety_margin_m; }

  /// "" when usable, else the first problem naming the field, its value and the allowed
  /// range, e.g. "firefly.beta0 = -1 is outside (0, 100]". NaN never passes.
  std::string validate() const;
};

/// The best of a set of lateral positions.
struct LateralOptimum {
  bool found = false;       ///< false when the set is empty
  double y_m = 0.0;         ///< from the tunnel axis
  double brightness = 0.0;  ///< eq. (19)
  double clearance_m = 0.0; ///< min |y - y_obs| (not minus W_v / 2 + M_s)
};

/// Eq. (17)-(19) for one cluster of obstacles.
///
/// Interval (eq. 17-18): |y| <= L = min(R_pipe - W_v/2 - M_s, theta_max R_pipe), both
/// limits symmetric about the axis (eq. 17: y_min = -R_pipe + W_v/2 + M_s, y_max =
/// R_pipe - W_v/2 - M_s). Brightness (eq. 19):
///   I(y) = D(y) - w_tilt(y) (|y| / R_pipe)^2 - w_center |y|,
///   D = d if d >= 0 else negative_clearance_factor * d,
///   d(y) = min_k |y - y_k| - (W_v / 2 + M_s),
/// with the dynamically weighted tilt penalty ("soft barrier")
///   w_tilt(y) = w_tilt / (1 - (|y| / L)^2),
/// equal to the prototype's constant w_tilt at the centre, doubled at 71 % of L, tenfold
/// at 95 % and infinite at the limit: I(+-L) = -inf. Offsets are kept sorted, so d(y)
/// costs one binary search, O(log M), instead of the prototype's scan over the M points.
class LateralCost {
 public:
  /// `obstacle_offsets_m`: lateral offsets of the obstacle points from the axis (any
  /// order, non-finite values are dropped); `radius_m`: R_pipe.
  LateralCost(std::vector<double> obstacle_offsets_m, double radius_m,
              const FireflyParams& params);

  double radius_m() const { return radius_m_; }
  /// L: the searched interval is [-L, L]; has_interval() is false when L <= 0 (a
  /// vehicle plus margins wider than the tunnel) or R_pipe is not positive and finite.
  double limit_m() const { return limit_m_; }
  double lower_m() const { return -limit_m_; }
  double upper_m() const { return limit_m_; }
  bool has_interval() const { return limit_m_ > 0.0; }
  double required_clearance_m() const { return required_m_; }
  const std::vector<double>& offsets_m() const { return offsets_m_; }

  /// min over obstacle points |y - y_k| (+inf without points); O(log M).
  double clearance_m(double y) const;
  /// The dynamic w_tilt(y) above (+inf at |y| >= L).
  double tilt_weight(double y) const;
  /// Eq. (19); -inf at or beyond the limit.
  double brightness(double y) const;

  /// The exact maximum of eq. (19) over [-L, L]: between consecutive breakpoints
  /// (obstacle offsets, midpoints between them, the points where d changes sign, 0)
  /// D is linear and the penalty convex, so I is concave there and its maximum is
  /// where the penalty's slope equals D's (bisection) or at an end. Gaps whose bound
  /// max D - min penalty cannot beat the best so far are skipped: O(M) in practice.
  LateralOptimum global_maximum() const;
  /// The maximum of eq. (19) over the positions with clearance_m(y) >= W_v/2 + M_s;
  /// found = false when there is none.
  LateralOptimum best_clear_position() const;
  /// The position of largest clearance in [-L, L] (the widest gap), O(M).
  LateralOptimum widest_gap() const;

 private:
  // Best of eq. (19) on [a, b], which lies between offsets k-1 and k (k = 0: left of
  // all, k = M: right of all), updating `best`.
  void maximise_in_gap(std::size_t k, double a, double b, LateralOptimum& best) const;
  void maximise_piece(double a, double b, double slope, LateralOptimum& best) const;
  // Penalty w_tilt(y) (y / R)^2 + w_center |y| and its slope for z = |y| >= 0.
  double penalty(double z) const;
  double penalty_slope(double z) const;

  std::vector<double> offsets_m_;
  double radius_m_ = 0.0;
  double limit_m_ = 0.0;
  double required_m_ = 0.0;
  double tilt_weight_ = 0.0;
  double centre_weight_ = 0.0;
  double negative_factor_ = 0.0;
};

/// Why Algorithm 2 stopped.
enum class FireflyStop {
  converged,        ///< the brightest firefly came within convergence_tolerance of the maximum
  fixed_point,      ///< an iteration moved no firefly (all equally bright): nothing can change
  iteration_limit,  ///< T iterations
  no_interval       ///< nothing to search (LateralCost::has_interval() is false)
};
const char* to_string(FireflyStop stop);

struct FireflyResult {
  LateralOptimum best;         ///< y_best = argmax I(y_i) at the end
  std::size_t iterations = 0;  ///< iterations of the t loop run
  std::size_t moves = 0;       ///< eq. (20) updates made
  FireflyStop stop = FireflyStop::no_interval;
  double maximum_brightness = 0.0;  ///< LateralCost::global_maximum().brightness
};

/// Algorithm 2 on `cost`.
///
/// - Initialise: y_i evenly across [-L, L] with jitter (FireflyParams::init_jitter_fraction).
/// - For t = 1..T: brightness I(y_i) of every firefly (eq. 19), then for every i, for
///   every j in ascending order with I(y_j) > I(y_i), eq. (20):
///     y_i <- y_i + beta0 exp(-gamma r_ij^2) (y_j^(t) - y_i) + alpha^(t) rand(-0.5, 0.5) s,
///   r_ij = |y_j^(t) - y_i|, s = random_step_fraction (y_max - y_min), then clamped to
///   eq. (17) and (18). As eq. (20) writes it, y_j^(t) is firefly j's position at the
///   start of iteration t, while y_i accumulates its own moves. alpha^(t+1) = rho alpha^(t).
/// - y_best = argmax_i I(y_i).
///
/// Exact shortcuts (same result as the plain double loop with the same random numbers):
/// brightness by binary search (LateralCost); the brighter-than set of each firefly from
/// one sort per iteration, as a bit mask visited in ascending j; random numbers from a
/// counter-based generator (SplitMix64's finaliser of seed and the move's (t, i, j)), so
/// four fireflies' independent update chains are interleaved.
/// Early stops: an iteration in which no firefly moves leaves every position and
/// brightness as they were, so every later one would too (`fixed_point`, exact); and,
/// since the brightest firefly never moves (no j is brighter) and the best brightness
/// therefore never falls, the run ends when it is within convergence_tolerance of
/// LateralCost::global_maximum() (`converged`): later iterations could raise it by no
/// more than that. With beta0 = 2.8 > 2 the swarm never collapses onto a point (a move
/// towards j within r < sqrt(ln(beta0 / 2) / gamma) = 0.47 m overshoots it by more
/// than r), so the fixed point is rare and the convergence stop is the one that acts.
/// Never throws; an empty interval gives stop = no_interval and best.found = false.
FireflyResult run_firefly(const LateralCost& cost, const FireflyParams& params);

}  // namespace flisp::ugv
