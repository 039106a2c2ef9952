#include "components/baseline_planners/informed_ellipse_sampler.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace flisp::baseline {

namespace ob = ompl::base;

namespace {

Eigen::Vector2d xy_of(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  return {values[0], values[1]};
}

}  // namespace

DiscGoal::DiscGoal(const ob::SpaceInformationPtr& si, const Eigen::Vector2d& centre,
                   double radius_m)
    : GoalRegion(si), centre_(centre) {
  setThreshold(radius_m);
}

double DiscGoal::distanceGoal(const ob::State* state) const {
  return (xy_of(state) - centre_).norm();
}

InformedEllipseSampler::InformedEllipseSampler(const ob::ProblemDefinitionPtr& problem,
                                               unsigned int max_attempts, std::uint64_t seed,
                                               double goal_bias)
    : InformedSampler(problem, max_attempts),
      start_(xy_of(problem->getStartState(0))),
      goal_(problem->getGoal()->as<DiscGoal>()->centre()),
      goal_radius_m_(problem->getGoal()->as<DiscGoal>()->getThreshold()),
      goal_bias_(goal_bias),
      random_(seed) {
  const ob::RealVectorBounds& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
  low_ = {bounds.low[0], bounds.low[1]};
  high_ = {bounds.high[0], bounds.high[1]};
}

bool InformedEllipseSampler::semi_axes(double cost, double& major, double& minor) const {
  if (!std::isfinite(cost)) return false;
  major = 0.5 * (cost + goal_radius_m_);
  const double half_focal = 0.5 * (goal_ - start_).norm();
  if (major <= half_focal) return false;
  minor = std::sqrt(major * major - half_focal * half_focal);
  return true;
}

bool InformedEllipseSampler::inside(const Eigen::Vector2d& p, double cost) const {
  return !std::isfinite(cost) || (p - start_).norm() + (p - goal_).norm() <= cost + goal_radius_m_;
}

bool InformedEllipseSampler::in_bounds(const Eigen::Vector2d& p) const {
  return (p.array() >= low_.array()).all() && (p.array() <= high_.array()).all();
}

Eigen::Vector2d InformedEllipseSampler::sample_box() {
  return {low_.x() + unit_(random_) * (high_.x() - low_.x()),
          low_.y() + unit_(random_) * (high_.y() - low_.y())};
}

Eigen::Vector2d InformedEllipseSampler::sample_ellipse(double major, double minor) {
  // Uniform in the unit disc, stretched onto the axes, turned onto start -> goal.
  const double radius = std::sqrt(unit_(random_));
  const double angle = 2.0 * M_PI * unit_(random_);
  const Eigen::Vector2d local(major * radius * std::cos(angle), minor * radius * std::sin(angle));
  const Eigen::Vector2d axis = goal_ - start_;
  const double heading = std::atan2(axis.y(), axis.x());
  const Eigen::Vector2d turned(std::cos(heading) * local.x() - std::sin(heading) * local.y(),
                               std::sin(heading) * local.x() + std::cos(heading) * local.y());
  return 0.5 * (start_ + goal_) + turned;
}

void InformedEllipseSampler::set(ob::State* state, const Eigen::Vector2d& p) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  values[0] = p.x();
  values[1] = p.y();
}

bool InformedEllipseSampler::sampleUniform(ob::State* state, const ob::Cost& max_cost) {
  if (unit_(random_) < goal_bias_) {
    set(state, goal_);
    return true;
  }
  double major = 0.0;
  double minor = 0.0;
  const bool ellipse = semi_axes(max_cost.value(), major, minor);
  const double box_area = (high_ - low_).prod();
  // Draw from whichever of the ellipse and the bounds is smaller, reject outside the other.
  const bool from_ellipse = ellipse && M_PI * major * minor < box_area;
  for (unsigned int attempt = 0; attempt < numIters_; ++attempt) {
    const Eigen::Vector2d p = from_ellipse ? sample_ellipse(major, minor) : sample_box();
    if (in_bounds(p) && inside(p, max_cost.value())) {
      set(state, p);
      return true;
    }
  }
  return false;
}

bool InformedEllipseSampler::sampleUniform(ob::State* state, const ob::Cost& min_cost,
                                           const ob::Cost& max_cost) {
  for (unsigned int attempt = 0; attempt < numIters_; ++attempt) {
    if (!sampleUniform(state, max_cost)) return false;
    if (!inside(xy_of(state), min_cost.value())) return true;
  }
  return false;
}

double InformedEllipseSampler::getInformedMeasure(const ob::Cost& current_cost) const {
  const double box_area = (high_ - low_).prod();
  double major = 0.0;
  double minor = 0.0;
  if (!semi_axes(current_cost.value(), major, minor)) {
    return std::isfinite(current_cost.value()) ? 0.0 : box_area;
  }
  return std::min(box_area, M_PI * major * minor);
}

ob::InformedSamplerPtr SeededPathLengthObjective::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& problem, unsigned int max_attempts) const {
  return std::make_shared<InformedEllipseSampler>(problem, max_attempts, seed_, goal_bias_);
}

}  // namespace flisp::baseline
