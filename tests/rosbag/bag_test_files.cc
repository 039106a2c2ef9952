#include "tests/rosbag/bag_test_files.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace flisp::rosbag::test {

std::string bags_dir() { return ROSBAG_TEST_BAGS; }

const std::vector<std::string>& bag_names() {
  static const std::vector<std::string> names = {"ouster_none", "ouster_bz2", "ouster_lz4"};
  return names;
}

std::string bag_path(const std::string& name) { return bags_dir() + "/" + name + ".bag"; }

core::JsonNode expected(const std::string& name) {
  return core::parse_json(read_bytes(bags_dir() + "/" + name + ".json"));
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) FAIL("cannot read " << path << " (did the fixture rosbag_make_bags run?)");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

std::size_t find_text(const std::string& bytes, const std::string& text, std::size_t from) {
  const std::size_t at = bytes.find(text, from);
  if (at == std::string::npos) FAIL("'" << text << "' not found after byte " << from);
  return at;
}

void put_u32(std::string& bytes, std::size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<char>(value >> (8 * i));
}

std::string fnv1a64(const uint8_t* data, std::size_t size) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 0x100000001b3ull;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

int64_t json_time_ns(const core::JsonNode& entry, const std::string& prefix) {
  return static_cast<int64_t>(entry.at(prefix + "_sec").number) * 1'000'000'000 +
         static_cast<int64_t>(entry.at(prefix + "_nsec").number);
}

}  // namespace flisp::rosbag::test
