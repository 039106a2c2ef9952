// Stage 9 of the FLISP UGV planner, second half (paper section IV-A-3/4: "prune
// redundant points from the path", Algorithm 2; shared/reference/flisp-parameters.md,
// row "pruning"): removal of redundant collinear points.
//
// The prototype's rule: a point within collinear_tolerance_m (0.05 m) of the line
// through its neighbours, whose projection falls inside the segment between them, is
// removed; the first and last points are always kept.
//
// Which neighbours. With the original neighbours every point is judged on its own, and
// a gentle arc (each point within 5 cm of its neighbours' chord) loses every point: its
// chord from first to last can be metres off. With the kept neighbours (left: the last
// point kept; right: the next input point) a removed point is within the tolerance of
// the segment it was tested against, but that segment is not final when the right
// neighbour is removed in turn: a = (0, 0), (1, 0.07), (2, 0.049), (3, 0) removes both
// middle points (0.045 m from a-(2, 0.049), then 0.049 m from a-(3, 0)) and leaves
// (1, 0.07) 0.07 m from the pruned path (the test shows it).
//
// So a point is removed only when it AND every point removed since the last kept point
// a lie within the tolerance of the segment from a to its right neighbour c, projecting
// inside it. Then each removed point's final segment is one it was checked against (by
// induction over the run: the run ends at a point that failed, whose predecessor's test
// used it as c), so the pruned path stays within the tolerance of every removed point,
// and, the tube around a segment being convex, of the whole input polyline.
//
// O(1) per point: the run is summarised by a cone of directions from a. A point p_j at
// distance d_j from a is within tol of the ray from a in a direction at angle g from
// (p_j - a) iff g <= asin(tol / d_j) (pi/2 when d_j <= tol; then the projection is
// also >= 0); the ray's segment covers the projection when |c - a| >= d_j. The run keeps
// the largest such d_j and a circular cone inside the intersection of the points' cones
// (two cones of half-angles al, be whose axes are g apart meet in a lens that holds the
// cone of half-angle (al + be - g) / 2 on the arc between the axes). The cone is
// conservative: a point may be kept that an exact test of the whole run would remove,
// never the reverse. The point itself is tested exactly against the segment a-c.
//
// Order in the pipeline: after pose correction (pose_correction.h counts points).
//
// @see paper Algorithm 2 ("prune redundant points"); docs/ugv_planner.md.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flisp::ugv {

/// shared/reference/flisp-parameters.md, row "pruning".
struct PathPruningParams {
  /// A point this close (inclusive) to the segment between its kept neighbours, with
  /// its projection inside it, is removed (prototype 0.05 m). 0: only exactly collinear
  /// points go.
  double collinear_tolerance_m = 0.05;

  /// "" when usable, else the first problem naming the field, its value and the allowed
  /// range, e.g. "path_pruning.collinear_tolerance_m = -1 is outside [0, 10] m". NaN
  /// never passes.
  std::string validate() const;
};

struct PathPruning {
  bool valid = false;
  std::string reason;                   ///< why not valid, naming the value; "" when valid
  std::vector<Eigen::Vector3d> path_m;  ///< the kept points, in order; empty when not valid
  std::vector<std::size_t> kept;        ///< their indices in the input, ascending
};

/// Removes the redundant collinear points of `path_m` (any frame, metres) as described
/// above, in one pass: O(n) time, no allocation beyond the result. Paths of 0, 1 or 2
/// points are returned as they are. Every input point is within collinear_tolerance_m
/// of the pruned path. Never throws: invalid params or a non-finite point give
/// valid = false and the reason (the caller still has the unpruned path).
PathPruning prune_collinear_points(const std::vector<Eigen::Vector3d>& path_m,
                                   const PathPruningParams& params = {});

}  // namespace flisp::ugv
