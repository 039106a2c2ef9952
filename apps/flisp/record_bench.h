// flisp bench record: `flisp record` (the real program, lz4) on simulator-sized
// OS1-64 clouds at 10 Hz and IMU at 100 Hz, then `flisp replay`'s read-and-
// publish path as fast as it goes (docs/benchmarks.md, "Recording").
#pragma once

#include "apps/flisp/commands.h"

namespace flisp::apps {

/// `args` as given after `bench`, starting with "record".
int record_bench(const Args& args);

}  // namespace flisp::apps
