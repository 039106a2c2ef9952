// The PCD fuzz target (pcd_fuzz.cc): libFuzzer's entry point (fuzz_target.h),
// and the planner parameters it plans with, for make_pcd_corpus.cc.
#pragma once

#include "tests/fuzz/fuzz_target.h"

#include "components/ugv_planner/ugv_planner_params.h"

namespace flisp::fuzz {

/// The planner's defaults, but planning on as few as 100 points, so that the
/// corpus's small scans (a few KB) reach every stage.
ugv::UgvPlannerParams pcd_fuzz_planner_params();

}  // namespace flisp::fuzz
