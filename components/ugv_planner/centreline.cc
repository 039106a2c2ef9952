#include "components/ugv_planner/centreline.h"

#include <stdexcept>
#include <string>

namespace flisp::ugv {

std::vector<Eigen::Vector2d> centreline(const std::vector<Eigen::Vector2d>& left,
                                        const std::vector<Eigen::Vector2d>& right) {
  if (left.size() != right.size()) {
    throw std::invalid_argument("centreline: the left edge has " + std::to_string(left.size()) +
                                " points and the right " + std::to_string(right.size()) +
                                "; eq. (9) pairs them one to one");
  }
  std::vector<Eigen::Vector2d> path;
  path.reserve(left.size());
  for (std::size_t i = 0; i < left.size(); ++i)
    path.push_back(0.5 * (left[i] + right[i]));  // Eq. (9)
  return path;
}

}  // namespace flisp::ugv
