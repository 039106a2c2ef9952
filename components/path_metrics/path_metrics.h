// Path quality as the paper measures it (section VI-A), shared by the mission
// summary and the benchmarks so both report the same numbers.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace flisp::metrics {

/// Path smoothness S = sum over consecutive segments of arccos(v̂_i · v̂_i+1)
/// [rad] (section VI-A). Zero-length segments are skipped (they have no
/// direction); fewer than two segments give 0.
double path_smoothness(const std::vector<Eigen::Vector3d>& path);

/// Path length: the sum of the segment lengths [m].
double path_length(const std::vector<Eigen::Vector3d>& path);

/// Path tortuosity τ = L_path / L_horizon, the horizon being the Euclidean
/// distance from the first to the last point (section VI-A). NaN when the two
/// coincide (a path that goes nowhere has no tortuosity).
double path_tortuosity(const std::vector<Eigen::Vector3d>& path);

}  // namespace flisp::metrics
