// What a fuzz target file (pcd_fuzz.cc, bag_fuzz.cc, mcap_fuzz.cc,
// ouster_*_fuzz.cc) gives: libFuzzer's entry point, and for the standalone
// driver (fuzz_driver.cc) a description of itself. libFuzzer provides its own
// main and never calls fuzz_target(), so the description must not need
// anything but the target file and the libraries under test (not
// fuzz_mutate.cc, not fuzz_driver.cc): the instrumented builds link the target
// file alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace flisp::fuzz {

struct FuzzTarget {
  /// The driver's name in its messages, e.g. "pcd_fuzz_driver".
  const char* name;
  /// Where --save-crash writes a failing input by default.
  const char* crash_file;
  /// What each outcome of an input means, for the statistics line ("N rejected
  /// by the loader, M planned"); LLVMFuzzerTestOneInput sets *last_outcome to
  /// the index of the last input's outcome.
  std::vector<const char*> outcomes;
  const int* last_outcome = nullptr;
  /// Seed inputs made in code, run before the corpus files given on the command
  /// line (then the command line may give none); nullptr: files only.
  std::vector<std::string> (*seeds)() = nullptr;
  /// A binary format: mutations by fuzz_mutate.h's mutate_u32 (u32 lengths,
  /// counts and offsets replaced by edge values, besides mutate's edits)
  /// instead of mutate.
  bool mutate_u32_fields = false;
};

/// Defined by each target file; called only by the standalone driver.
const FuzzTarget& fuzz_target();

}  // namespace flisp::fuzz
