// flisp bench compare: FLISP against grid A* and Informed RRT* on the same
// simulated frames (the paper's Tables I and III; tests/bench/compare_run.h,
// docs/benchmarks.md).
#pragma once

#include "apps/flisp/commands.h"

namespace flisp::apps {

/// `args` as given after `bench`, starting with "compare".
int compare_bench(const Args& args);

}  // namespace flisp::apps
