// The PCD fuzz target (pcd_fuzz.cc): libFuzzer's entry point, and how far the
// last input got, for the standalone driver's statistics.
#pragma once

#include <cstddef>
#include <cstdint>

#include "components/ugv_planner/ugv_planner_params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace flisp::fuzz {

enum class PcdFuzzOutcome {
  rejected,  ///< a PcdError from the loader's checks
  loaded,    ///< loaded; the planner refused it (invalid_input or stopped)
  planned    ///< loaded and planned (ok or degraded)
};
extern PcdFuzzOutcome last_pcd_fuzz_outcome;

/// The planner's defaults, but planning on as few as 100 points, so that the
/// corpus's small scans (a few KB) reach every stage.
ugv::UgvPlannerParams pcd_fuzz_planner_params();

}  // namespace flisp::fuzz
