// Test components for whole-simulator tests: a driver that commands the
// vehicles from simulated time alone (so two runs command the same), and a
// digest sink that keeps, per topic, the stamp and a hash of every message.
// Compile sim_probes.cc into the test executable; it registers both.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace flisp::sim::test {

/// (stamp [ns], FNV-1a hash of the message's content) per message, per topic.
using Digest = std::map<std::string, std::vector<std::pair<int64_t, uint64_t>>>;

/// What the digest sink saw since the last reset.
Digest take_digest();
void reset_digest();
std::size_t digest_count(const std::string& topic);

}  // namespace flisp::sim::test
