// flisp bench uav: the FLISP UAV planner (components/uav_planner) on one thread
// over simulated OS1-64 sweeps of several worlds, each with the UGV planner's path
// (docs/benchmarks.md).
#pragma once

#include "apps/flisp/commands.h"

namespace flisp::apps {

/// `args` as given after `bench`, starting with "uav".
int uav_bench(const Args& args);

}  // namespace flisp::apps
