// Parameters of the FLISP UGV planner (paper section IV-A), one group per stage.
// Defaults are the authors' prototype values (shared/reference/flisp-parameters.md)
// except where the paper and the prototype disagree, where the paper wins; the
// field comments say which. Units are in the names (_m, _rad, _mps2). In config
// files every group is a mapping of its own (docs/ugv_planner.md).
#pragma once

#include <string>

#include "components/ugv_planner/floor_projection.h"
#include "components/ugv_planner/lateral_avoidance.h"
#include "components/ugv_planner/obstacle_detection.h"
#include "components/ugv_planner/path_pruning.h"
#include "components/ugv_planner/pose_correction.h"
#include "components/ugv_planner/stage_params.h"
#include "components/ugv_planner/step_loss.h"

namespace flisp::ugv {

struct UgvPlannerParams {
  InputCheckParams input;
  AttitudeParams attitude;
  BinningParams binning;
  CurvatureFitParams fit;
  OutlierParams outliers;
  FloorProjectionParams floor_projection;
  ObstacleDetectionParams obstacles;
  /// Stage 8. Its height band and blocking rule (gather.*, min_points_to_block) are
  /// not its own: plan() takes them from `obstacles`.
  LateralAvoidanceParams avoidance;
  PoseCorrectionParams pose_correction;
  PathPruningParams path_pruning;
  StepLossParams step_loss;

  /// "" when every field is in range and the fields agree with each other, else a
  /// message naming the field, its value and what is allowed, e.g.
  /// "binning.horizon_m = -5 is outside (0, 1000] m". NaN is never allowed.
  std::string validate() const;
};

}  // namespace flisp::ugv
