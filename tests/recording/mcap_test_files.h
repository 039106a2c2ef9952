// Test support: small MCAP files written by our writer, with known contents.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/recording/mcap_compression.h"

namespace flisp::recording::test {

struct TestMessage {
  uint16_t channel;
  uint64_t log_time;
  uint64_t publish_time;
  std::vector<uint8_t> data;
};

/// Two channels ("a/points", "b/pose") with IDL schemas; messages of varied
/// sizes, log times 1e9 + 1e6 * i, interleaved.
std::vector<TestMessage> test_messages(std::size_t count);

/// Writes `messages` to `path`; small chunks so that there are several.
void write_test_file(const std::string& path, mcap::Compression compression,
                     const std::vector<TestMessage>& messages, uint64_t chunk_size = 4096);

std::vector<uint8_t> read_bytes(const std::string& path);
void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace flisp::recording::test
