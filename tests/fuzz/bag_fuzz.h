// The ROS bag fuzz target (bag_fuzz.cc): libFuzzer's entry point, and how far
// the last input got, for the standalone driver's statistics.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace flisp::fuzz {

enum class BagFuzzOutcome {
  rejected,  ///< a BagError while opening (header, index, chunk records)
  opened,    ///< opened; a message or chunk failed (BagError) or nothing to import
  imported   ///< every message read and every PointCloud2/Imu converted to CDR
};
extern BagFuzzOutcome last_bag_fuzz_outcome;

}  // namespace flisp::fuzz
