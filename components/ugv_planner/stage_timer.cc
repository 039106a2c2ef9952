#include "components/ugv_planner/stage_timer.h"

namespace flisp::ugv {

ScopedStageTimer::ScopedStageTimer(StageTimings& timings, const char* stage)
    : timings_(timings), stage_(stage), start_(std::chrono::steady_clock::now()) {}

ScopedStageTimer::~ScopedStageTimer() {
  const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start_;
  timings_.push_back({stage_, elapsed.count()});
}

double stage_duration_ms(const StageTimings& timings, const std::string& stage) {
  for (const auto& timing : timings) {
    if (timing.stage == stage) return timing.duration_ms;
  }
  return -1.0;
}

}  // namespace flisp::ugv
