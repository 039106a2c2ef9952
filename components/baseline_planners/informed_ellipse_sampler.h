// Method II's informed sampling (Gammell et al., "Informed RRT*", the paper's
// ref. [59]) for a 2D path-length problem, drawing from a generator seeded by the
// caller: OMPL's own PathLengthDirectInfSampler seeds its generator from a
// process-wide seed sequence, so its samples differ from call to call and a frame
// could not be replanned identically. Internal to flisp_rrt_planner (OMPL headers).
#pragma once

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace flisp::baseline {

/// The goal: a disc of `radius_m` about `centre` (OMPL's goal threshold).
class DiscGoal : public ompl::base::GoalRegion {
 public:
  DiscGoal(const ompl::base::SpaceInformationPtr& si, const Eigen::Vector2d& centre,
           double radius_m);
  double distanceGoal(const ompl::base::State* state) const override;
  const Eigen::Vector2d& centre() const { return centre_; }

 private:
  Eigen::Vector2d centre_;
};

/// Uniform samples of the informed set of a path-length problem in the plane from
/// the start to a DiscGoal: the ellipse |x - start| + |x - goal| <= c + r (c the
/// best cost so far, r the goal's radius, since reaching the disc costs at least
/// |x - goal| - r), intersected with the space's bounds; the whole bounds before a
/// first solution. With probability `goal_bias` a sample is the goal's centre
/// (RRT*'s goal bias, which OMPL applies only to goals it can sample itself).
class InformedEllipseSampler : public ompl::base::InformedSampler {
 public:
  InformedEllipseSampler(const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_attempts,
                         std::uint64_t seed, double goal_bias);

  bool sampleUniform(ompl::base::State* state, const ompl::base::Cost& max_cost) override;
  bool sampleUniform(ompl::base::State* state, const ompl::base::Cost& min_cost,
                     const ompl::base::Cost& max_cost) override;
  bool hasInformedMeasure() const override { return true; }
  /// Area of the informed set (at most the bounds' area) [m^2].
  double getInformedMeasure(const ompl::base::Cost& current_cost) const override;

 private:
  /// Semi-axes of the ellipse for cost c; false when c bounds no ellipse
  /// (infinite) or an empty one.
  bool semi_axes(double cost, double& major, double& minor) const;
  bool inside(const Eigen::Vector2d& p, double cost) const;
  bool in_bounds(const Eigen::Vector2d& p) const;
  Eigen::Vector2d sample_box();
  Eigen::Vector2d sample_ellipse(double major, double minor);
  static void set(ompl::base::State* state, const Eigen::Vector2d& p);

  Eigen::Vector2d start_;
  Eigen::Vector2d goal_;
  double goal_radius_m_;
  Eigen::Vector2d low_;
  Eigen::Vector2d high_;
  double goal_bias_;
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

/// Path length with informed samples from InformedEllipseSampler(seed, goal_bias).
class SeededPathLengthObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  SeededPathLengthObjective(const ompl::base::SpaceInformationPtr& si, std::uint64_t seed,
                            double goal_bias)
      : PathLengthOptimizationObjective(si), seed_(seed), goal_bias_(goal_bias) {}
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_attempts) const override;

 private:
  std::uint64_t seed_;
  double goal_bias_;
};

}  // namespace flisp::baseline
