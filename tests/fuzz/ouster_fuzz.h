// The Ouster driver's fuzz targets (ouster_packet_fuzz.cc, ouster_pcap_fuzz.cc)
// share a standalone driver (ouster_fuzz_driver.cc): each target supplies its
// seed inputs, made in code from the simulator's packets, so no binary corpus
// is checked in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace flisp::fuzz {

/// The target's seed inputs.
std::vector<std::string> ouster_fuzz_seeds();

}  // namespace flisp::fuzz
