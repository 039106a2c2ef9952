// `flisp bench transport`: latency and throughput of the framework's message
// transport for flisp::msg::PointCloud of 1 KiB and 1 MiB, in three cases
// measured in one run:
//
//   1. in-process: a bench source and a bench sink component in one
//      core::runtime::Process (deployment made in code). Zero-copy is checked:
//      the sink must see the very payload buffer the source published.
//   2. framework, process to process: the source in this process, the sink in
//      a child process (this program re-executed with `--role sink`), both
//      core::runtime::Process instances of the same deployment.
//   3. raw Fast DDS, process to process: a DataWriter here and a DataReader in
//      a child (`--role raw-sink`) with the framework's own QoS
//      (core/runtime/dds_settings.h) and type support: the baseline.
//
// The measured port is reliable, volatile, KEEP_LAST `depth` (default 4) and
// queued, on both sides and in all three cases.
//
// Each case and size is run at 10 Hz and 20 Hz for `messages` messages, then
// at rising rates (a ladder up to 100 kHz) until a step loses messages or the
// sender cannot reach 90% of the rate; the last step without loss is the
// "highest sustainable rate".
//
// Latency is sink receive time (handler entry) minus publish time, both from
// the steady clock (CLOCK_MONOTONIC, shared by the processes of one host): for
// the benchmark only, header.stamp carries the steady-clock send time.
//
// The child processes talk to this one through their stdin/stdout (line
// commands "count", "take", "quit"; answers start with '@'), so nothing but
// the measured topic crosses DDS.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace flisp::bench {

struct TransportBenchOptions {
  bool quick = false;          ///< short smoke run (< 30 s): 10 messages a step, coarse ladder
  uint64_t messages = 0;       ///< messages per fixed-rate step; 0: 200 (quick: 10)
  uint32_t domain_id = 90;     ///< DDS domain of the benchmark's participants, 0..232
  /// History and input-queue depth of the measured port on both sides (framework
  /// and raw alike), 1..1000; 4 as the demo's cloud monitor.
  uint32_t depth = 4;
  /// The framework sinks' input with QoS::run_inline (in one process the
  /// handler runs on the publisher's thread, across processes on Fast DDS's
  /// listener thread); the raw DDS sink handles samples on the listener
  /// thread either way.
  bool run_inline = false;
  std::string json_file;       ///< "" or where to write the results as JSON
  /// How to run this program's sink roles: the program and the arguments that
  /// precede `--role ...`, e.g. {"/proc/self/exe", "bench", "transport"}.
  std::vector<std::string> self_command;
  /// Polled during the run; returning true aborts it (SIGINT). May be empty.
  std::function<bool()> cancelled;

  /// "" when usable, else which field is wrong, its value and what is allowed.
  std::string validate() const;
};

/// One measured step: one case, one message size, one target rate.
struct TransportStep {
  std::string case_id;          ///< "in_process", "framework", "raw_dds"
  uint32_t bytes = 0;           ///< size of PointCloud::data
  std::string label;            ///< "10 Hz", "20 Hz", "max" (table rows) or the rate (sweep)
  double target_hz = 0.0;
  uint64_t sent = 0;
  uint64_t received = 0;        ///< distinct sequence numbers of this step received
  uint64_t lost = 0;
  double p50_us = 0.0;          ///< latency percentiles over the received messages [us]
  double p99_us = 0.0;
  double max_us = 0.0;
  double achieved_hz = 0.0;     ///< send rate reached: (sent - 1) / send window
  double mib_per_s = 0.0;       ///< delivered payload throughput [MiB/s]
  double send_call_p50_us = 0.0;///< duration of the publish()/write() call [us]
  uint64_t same_buffer = 0;     ///< in-process: received with the published payload buffer
  bool sustainable = false;     ///< no loss and achieved_hz >= 90% of target_hz
  bool ladder_cap = false;      ///< "max" row: the top of the ladder passed too
};

/// A target of the brief with its measured value.
struct TargetCheck {
  std::string name;
  std::string measured;         ///< printable value with unit
  bool pass = false;
};

struct TransportBenchReport {
  std::vector<TransportStep> table;   ///< rows of the Markdown table
  std::vector<TransportStep> sweep;   ///< every step run, in order
  std::vector<TargetCheck> targets;
  std::vector<std::string> findings;  ///< framework-overhead measurements, one line each
};

/// Runs the benchmark, printing progress, the Markdown table, the ratios, the
/// targets (PASS/MISS) and the overhead findings to `out`; writes JSON when
/// options.json_file is set, and removes Fast DDS shared-memory leftovers
/// (`fastdds shm clean`) at the end. Throws std::invalid_argument for bad
/// options and std::runtime_error when a case cannot run (a child that does
/// not start or never receives, a JSON file that cannot be written).
TransportBenchReport run_transport_bench(const TransportBenchOptions& options, std::ostream& out);

/// The child roles (`--role sink` / `--role raw-sink`): runs the sink until
/// "quit" or end of stdin, answering commands on stdout. Returns the exit status.
enum class SinkKind { kFramework, kRawDds };
int run_transport_sink(SinkKind kind, uint32_t domain_id, uint32_t depth, bool run_inline,
                       const std::function<bool()>& cancelled);

/// The Markdown table of a report (also part of what run_transport_bench prints).
std::string markdown_table(const TransportBenchReport& report);

}  // namespace flisp::bench
