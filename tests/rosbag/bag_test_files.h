// The bags tests/rosbag/make_test_bags.py writes with Debian's python3-rosbag
// (ctest fixture rosbag_bags), the JSON of what it wrote, and byte helpers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/json_reader.h"

namespace flisp::rosbag::test {

/// Directory of the python-written bags (ROSBAG_TEST_BAGS, set by CMake).
std::string bags_dir();
/// "ouster_none", "ouster_bz2", "ouster_lz4": one per compression.
const std::vector<std::string>& bag_names();
/// bags_dir()/NAME.bag
std::string bag_path(const std::string& name);
/// What the python script wrote into bag NAME (bags_dir()/NAME.json).
core::JsonNode expected(const std::string& name);

std::string read_bytes(const std::string& path);
void write_bytes(const std::string& path, const std::string& bytes);
/// Offset of the first `text` at or after `from`; fails the test when there is none.
std::size_t find_text(const std::string& bytes, const std::string& text, std::size_t from = 0);
void put_u32(std::string& bytes, std::size_t offset, uint32_t value);

/// FNV-1a 64 as hex, as make_test_bags.py computes it.
std::string fnv1a64(const uint8_t* data, std::size_t size);

/// sec * 1e9 + nsec of entry fields PREFIX_sec and PREFIX_nsec.
int64_t json_time_ns(const core::JsonNode& entry, const std::string& prefix);

}  // namespace flisp::rosbag::test
