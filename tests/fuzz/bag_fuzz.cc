// Fuzz target for the ROS bag reader and import (components/rosbag): bytes ->
// BagReader -> every message's ROS bytes, then open_bag_source -> every
// PointCloud2 / Imu as CDR. libFuzzer's entry point; built with clang and
// -fsanitize=fuzzer,address (FLISP_FUZZ=ON: bag_fuzzer) or with
// fuzz_driver.cc's standalone main (ctest fuzz_bag_short). docs/rosbag.md.
//
// Acceptable outcomes: a BagError, or std::invalid_argument from the topic
// selection (no importable topic). Everything else aborts, so the fuzzer
// reports it: another exception, an index out of time order, a message outside
// its chunk, CDR without its encapsulation header.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "tests/fuzz/fuzz_target.h"

#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_reader.h"
#include "components/rosbag/bag_source.h"

namespace {

// How far the last input got, for the standalone driver's statistics.
enum Outcome : int {
  kRejected,  ///< a BagError while opening (header, index, chunk records)
  kOpened,    ///< opened; a message or chunk failed (BagError) or nothing to import
  kImported   ///< every message read and every PointCloud2/Imu converted to CDR
};
int g_outcome = kRejected;

}  // namespace

// A binary format: the driver also edits u32 lengths and counts, what a bag
// reader trusts most.
const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{
      "bag_fuzz_driver",
      "bag_fuzz_crash.bag",
      {"rejected on opening", "opened with a bad message or nothing to import", "imported"},
      &g_outcome,
      nullptr,
      true};
  return target;
}

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "bag_fuzz: %s\n", what);
  std::abort();
}

flisp::rosbag::BagReader open(const std::uint8_t* data, std::size_t size) {
  flisp::rosbag::BagLimits limits;
  limits.max_chunk_bytes = std::uint64_t{8} << 20;  // keep each run fast
  return flisp::rosbag::BagReader(flisp::rosbag::memory_bag_input(data, size), "fuzz.bag", limits);
}

// Every message's raw bytes, whatever its type.
void read_raw(flisp::rosbag::BagReader& bag) {
  int64_t last = INT64_MIN;
  for (const flisp::rosbag::BagIndexEntry& entry : bag.index()) {
    if (entry.time_ns < last) fail("index out of time order");
    last = entry.time_ns;
    const flisp::rosbag::BagMessage message = bag.read(entry);
    if (message.connection != &bag.connections()[entry.connection]) fail("message of another connection");
    if (message.size > bag.chunks()[entry.chunk].uncompressed_size) fail("message larger than its chunk");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  g_outcome = kRejected;
  try {
    flisp::rosbag::BagReader bag = open(data, size);
    g_outcome = kOpened;
    read_raw(bag);
    const auto source = flisp::rosbag::open_bag_source(open(data, size), {});
    flisp::recording::RecordedMessage message;
    while (source->next(message)) {
      if (message.data.size() < 4 || message.data[0] != 0) fail("CDR without its encapsulation header");
      if (message.topic_index >= source->topics().size()) fail("message of no topic");
    }
    g_outcome = kImported;
  } catch (const flisp::rosbag::BagError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
