// Fuzz target for the PCD path: bytes -> components/pcd_io -> the UGV planner.
// libFuzzer's entry point; built with clang and -fsanitize=fuzzer,address
// (FLISP_FUZZ=ON) or with fuzz_driver.cc's standalone main (ctest fuzz_pcd_short).
// See docs/build.md, "Fuzzing".
//
// PCD_FUZZ_LOADER_ONLY=1 in the environment stops after loading (the loader
// alone, faster).
//
// Acceptable outcomes: a PcdError from our own checks, or a frame the planner
// plans on without throwing. Everything else aborts, so the fuzzer reports it:
// a PcdError from PCL's reader (our checks let through a file PCL refuses), a
// frame whose size disagrees with its header, a path on a refused plan, a
// non-finite path point.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "tests/fuzz/pcd_fuzz.h"

#include "components/pcd_io/pcd_frame.h"
#include "components/ugv_planner/ugv_planner.h"

namespace {

// How far the last input got, for the standalone driver's statistics.
enum Outcome : int {
  kRejected,  ///< a PcdError from the loader's checks
  kLoaded,    ///< loaded; the planner refused it (invalid_input or stopped)
  kPlanned    ///< loaded and planned (ok or degraded)
};
int g_outcome = kRejected;

}  // namespace

namespace flisp::fuzz {

ugv::UgvPlannerParams pcd_fuzz_planner_params() {
  ugv::UgvPlannerParams params;
  params.input.min_valid_points = 100;
  return params;
}

const FuzzTarget& fuzz_target() {
  static const FuzzTarget target{
      "pcd_fuzz_driver",
      "pcd_fuzz_crash.pcd",
      {"rejected by the loader", "loaded and refused by the planner", "planned"},
      &g_outcome};
  return target;
}

}  // namespace flisp::fuzz

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "pcd_fuzz: %s %s\n", what, detail.c_str());
  std::abort();
}

flisp::pcd::PcdLimits fuzz_limits() {
  flisp::pcd::PcdLimits limits;
  limits.max_cloud_bytes = std::uint64_t{8} << 20;  // keep each run fast
  return limits;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const flisp::pcd::PcdLimits limits = fuzz_limits();
  static const flisp::ugv::UgvPlannerParams params = flisp::fuzz::pcd_fuzz_planner_params();
  g_outcome = kRejected;
  flisp::pcd::PcdFrame frame;
  try {
    frame = flisp::pcd::load_pcd_buffer(data, size, "fuzz.pcd", limits);
  } catch (const flisp::pcd::PcdError& error) {
    if (std::strncmp(error.message().c_str(), "PCL's reader", 12) == 0) {
      fail("our checks let through a file PCL's reader refused:", error.what());
    }
    return 0;
  }
  if (frame.xyz.size() != 3 * frame.size() || frame.size() != frame.header.points ||
      (!frame.intensity.empty() && frame.intensity.size() != frame.size())) {
    fail("frame size differs from its header");
  }
  if (!frame.empty() && !frame.view().check().empty()) fail("bad view:", frame.view().check());
  g_outcome = kLoaded;
  static const bool skip_planner = std::getenv("PCD_FUZZ_LOADER_ONLY") != nullptr;
  if (skip_planner) return 0;
  const flisp::ugv::UgvPlan plan = flisp::ugv::plan(frame.view(), {0.0, 0.0, 9.81}, params);
  const bool planned = plan.status == flisp::ugv::PlanStatus::ok ||
                       plan.status == flisp::ugv::PlanStatus::degraded;
  if (planned) g_outcome = kPlanned;
  if (!planned && !plan.path_m.empty()) fail("a path on a refused plan:", plan.reason);
  for (const Eigen::Vector3d& p : plan.path_m) {
    if (!p.allFinite()) fail("a non-finite path point:", plan.reason);
  }
  return 0;
}
