// `flisp bench ugv`: the FLISP UGV planner's time per frame, per stage, and its
// memory, on a fixed set of OS1-64-sized synthetic scans (64 x 1024 points:
// straight, yawed and offset, left and right bends, people, water holes with
// noise and dropouts), made once by the analytic ray caster of
// tests/ugv_planner/tunnel_scan.h and planned over and over by one UgvPlanner on
// one thread.
//
// Frames are planned in blocks of 50 consecutive frames of one scenario, the
// scenarios in turn, so the stateful parts (the step-loss watch) see a steady
// stream as on a vehicle. Reported: per stage and total, median, p99 and max;
// per scenario, total median and p99 and the plan statuses; peak RSS; heap in use
// after warm-up and at the end (glibc mallinfo2), whose difference is the memory
// growth. Targets (issue 3): median <= 0.5 ms, p99 <= 2 ms, no memory growth.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>

namespace flisp::bench {

struct UgvBenchOptions {
  std::size_t frames = 10000;  ///< planning cycles measured (after warm-up)
  /// Polled between frames; returning true aborts the run (SIGINT). May be empty.
  std::function<bool()> cancelled;
};

/// Runs the benchmark, printing Markdown tables and PASS/MISS per target to `out`.
/// Returns false when cancelled.
bool run_ugv_bench(const UgvBenchOptions& options, std::ostream& out);

}  // namespace flisp::bench
