// components/mavlink against an independent implementation, the npm package
// node-mavlink (tests/node/check_mavlink.mjs): it decodes the frames our
// encoder writes, and our parser decodes the frames its serializer writes;
// every field of every message must agree. Fails, not skips, when
// tests/node/node_modules/node-mavlink is missing.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "components/mavlink/mavlink_parser.h"
#include "tests/mavlink/mavlink_fields.h"
#include "tests/support/child_process.h"

using namespace flisp::mavlink;
using namespace std::chrono_literals;
using flisp::mavlink::test::Fields;

namespace {

std::string node_script() {
  const std::string node_dir = flisp::test::source_path("tests/node");
  if (!std::filesystem::is_directory(node_dir + "/node_modules/node-mavlink")) {
    FAIL("the independent MAVLink implementation is not installed: run `npm ci --prefix tests/node` in the source tree");
  }
  return node_dir + "/check_mavlink.mjs";
}

// Runs the script; its output lines.
std::vector<std::string> run_node(const std::string& mode, const std::string& file) {
  flisp::test::ChildProcess node({"/usr/bin/node", node_script(), mode, file});
  const int status = node.wait_exit(60s);
  INFO("node check_mavlink.mjs " << mode << " printed:\n" << node.output());
  REQUIRE(status == 0);
  std::vector<std::string> lines;
  std::istringstream in(node.output());
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

void check_same_fields(const Fields& ours, const Fields& theirs) {
  for (const auto& [field, value] : theirs) {
    INFO("field " << field);
    REQUIRE(ours.count(field) == 1);
    CHECK(ours.at(field) == value);
  }
  CHECK(ours.size() == theirs.size());
}

}  // namespace

TEST_CASE("node-mavlink decodes every message our encoder writes, field by field") {
  const std::string dir = flisp::test::make_temp_dir("mavlink_independent");
  const std::string file = dir + "/ours.bin";
  Sender sender{7, 191, 250};  // the sequence wraps inside the file
  const std::vector<std::vector<std::uint8_t>> frames = flisp::mavlink::test::sample_frames(sender);
  std::vector<std::uint8_t> bytes;
  std::vector<Fields> expected;
  Parser parser([&](const Frame& f) { expected.push_back(flisp::mavlink::test::frame_fields(f)); });
  for (const auto& frame : frames) {
    bytes.insert(bytes.end(), frame.begin(), frame.end());
    parser.feed(frame);
  }
  REQUIRE(expected.size() == frames.size());
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));

  const std::vector<std::string> lines = run_node("decode", file);
  REQUIRE(lines.size() == expected.size());  // no CRC_ERROR or UNKNOWN lines
  for (std::size_t i = 0; i < lines.size(); ++i) {
    INFO("frame " << i << ": " << lines[i]);
    check_same_fields(expected[i], flisp::mavlink::test::parse_fields_line(lines[i]));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("our parser decodes every message node-mavlink's serializer writes, field by field") {
  const std::string dir = flisp::test::make_temp_dir("mavlink_independent");
  const std::string file = dir + "/theirs.bin";
  const std::vector<std::string> lines = run_node("encode", file);
  REQUIRE(lines.size() == 8);

  std::ifstream in(file, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<Frame> frames;
  Parser parser([&](const Frame& f) { frames.push_back(f); });
  // three pieces, as datagrams or serial reads might bring them
  const std::size_t third = bytes.size() / 3;
  parser.feed(bytes.data(), third);
  parser.feed(bytes.data() + third, third);
  parser.feed(bytes.data() + 2 * third, bytes.size() - 2 * third);
  parser.finish();
  REQUIRE(frames.size() == lines.size());
  for (std::size_t r = 0; r < kRejectReasons; ++r) CHECK(parser.stats().rejected[r] == 0);
  CHECK(parser.stats().lost_frames == 0);
  bool trimmed = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    INFO("frame " << i << ": " << lines[i]);
    check_same_fields(flisp::mavlink::test::frame_fields(frames[i]), flisp::mavlink::test::parse_fields_line(lines[i]));
    trimmed = trimmed || frames[i].wire_length < frames[i].payload.size();
  }
  CHECK(trimmed);  // node-mavlink cut zeros too, and we padded them back
  std::filesystem::remove_all(dir);
}
