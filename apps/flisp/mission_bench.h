// flisp bench mission: the closed-loop mission (config/missions/tunnel.yaml) run
// twice for the same simulated time, once as fast as the machine goes and once
// at real-time pace, each in its own `flisp run` child process; prints whether
// the mission keeps up with the 10 Hz LiDAR in real time and the CPU share of
// each component (docs/benchmarks.md).
#pragma once

#include "apps/flisp/commands.h"

namespace flisp::apps {

/// `args` as given after `bench`, starting with "mission".
int mission_bench(const Args& args);

}  // namespace flisp::apps
