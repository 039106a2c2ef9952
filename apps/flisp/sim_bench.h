// flisp bench sim: the simulated OS1-64 (ray caster + sensor model) on one
// thread over a world's mesh (docs/benchmarks.md).
#pragma once

#include "apps/flisp/commands.h"

namespace flisp::apps {

/// `args` as given after `bench`, starting with "sim".
int sim_bench(const Args& args);

}  // namespace flisp::apps
