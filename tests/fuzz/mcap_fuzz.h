// The MCAP fuzz target (mcap_fuzz.cc): libFuzzer's entry point, and how far the
// last input got, for the standalone driver's statistics (mcap_fuzz_driver.cc).
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace flisp::fuzz {

enum class McapFuzzOutcome {
  rejected,   ///< McapReader refused it at open (magic, Header, summary)
  refused,    ///< opened; a McapError later (a record, a chunk, a CRC)
  read        ///< every message read by the source
};
extern McapFuzzOutcome last_mcap_fuzz_outcome;

}  // namespace flisp::fuzz
