// Malformed bags (python3-rosbag's bags, cut and corrupted): each is a BagError
// naming the file, the byte and the record, never a crash or a wrong message.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "components/rosbag/bag_error.h"
#include "components/rosbag/bag_reader.h"
#include "components/rosbag/bag_source.h"
#include "tests/rosbag/bag_test_files.h"
#include "tests/support/child_process.h"

namespace flisp::rosbag {
namespace {

using Catch::Contains;

const char* kName = "bad.bag";

// The BagError of opening `bytes` and converting every importable message.
BagError error_of(const std::string& bytes) {
  try {
    BagReader bag(memory_bag_input(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), kName);
    const auto source = open_bag_source(std::move(bag), {});
    recording::RecordedMessage message;
    while (source->next(message)) {
    }
  } catch (const BagError& error) {
    INFO(error.what());
    CHECK(error.where().file == kName);
    return error;
  }
  FAIL("read without an error");
  throw std::logic_error("unreachable");
}

std::string bag(const std::string& name) { return test::read_bytes(test::bag_path(name)); }

// The first chunk record of a bag and the message records in it, from the index.
struct Layout {
  BagChunk chunk;
  std::vector<uint32_t> message_offsets;  // in the first chunk's uncompressed data
};

Layout layout_of(const std::string& name) {
  BagReader reader(test::bag_path(name));
  Layout layout{reader.chunks().at(0), {}};
  for (const BagIndexEntry& entry : reader.index()) {
    if (entry.chunk == 0) layout.message_offsets.push_back(entry.offset);
  }
  return layout;
}

TEST_CASE("files that are not there, not files, or not bags", "[rosbag][errors]") {
  CHECK_THROWS_WITH(BagReader("/nonexistent/x.bag"), "/nonexistent/x.bag: cannot open the bag (No such file or directory)");
  CHECK_THROWS_WITH(BagReader(test::bags_dir()), Contains("is a directory, not a bag"));
  CHECK_THROWS_WITH(BagReader("/dev/null"), Contains("is not a regular file"));
  CHECK_THAT(error_of("").what(), Contains("bad.bag: byte 0: not a ROS bag"));
  CHECK_THAT(error_of("PK\3\4 a zip file").what(), Contains("not a ROS bag: it does not start with '#ROSBAG V2.0'"));
  CHECK_THAT(error_of("#ROSBAG V1.2\n...").what(), Contains("ROS bag version '1.2' is not supported (only 2.0)"));
}

TEST_CASE("a bag cut anywhere is an error at a byte, never a crash", "[rosbag][errors]") {
  for (const std::string& name : test::bag_names()) {
    INFO(name);
    const std::string bytes = bag(name);
    std::set<std::size_t> cuts;
    for (std::size_t i = 0; i < 400; ++i) cuts.insert(bytes.size() * i / 400);
    // Around every record boundary of the data and index sections.
    for (std::size_t at = bytes.find("op="); at != std::string::npos; at = bytes.find("op=", at + 1)) {
      for (std::size_t delta = 0; delta < 16 && delta <= at; ++delta) cuts.insert(at - delta);
    }
    cuts.insert(bytes.size() - 1);
    for (const std::size_t cut : cuts) {
      INFO("cut at " << cut);
      const BagError error = error_of(bytes.substr(0, cut));
      if (cut >= 13) CHECK(error.where().byte >= 0);
    }
  }
}

TEST_CASE("a bag without an index, cut inside a chunk", "[rosbag][errors]") {
  std::string bytes = bag("ouster_lz4");
  const std::size_t at = test::find_text(bytes, "index_pos=") + 10;
  bytes.replace(at, 8, std::string(8, '\0'));
  const Layout layout = layout_of("ouster_lz4");
  const BagError error = error_of(bytes.substr(0, layout.chunk.data_offset + 100));
  CHECK(error.where().byte == static_cast<int64_t>(layout.chunk.position));
  CHECK_THAT(error.what(), Contains("chunk record: truncated or bad data length"));
}

TEST_CASE("corrupted lengths", "[rosbag][errors]") {
  const std::string original = bag("ouster_none");
  const Layout layout = layout_of("ouster_none");
  const std::string at_chunk = "bad.bag: byte " + std::to_string(layout.chunk.position) + ": ";

  std::string bytes = original;
  test::put_u32(bytes, layout.chunk.position, 0x7FFFFFFF);
  CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + "record: header length 2147483647 is past the end"));

  bytes = original;
  test::put_u32(bytes, layout.chunk.data_offset - 4, 0xFFFFFF00u);
  CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + "chunk record: truncated or bad data length: 4294967040 bytes"));

  // A header field longer than its header.
  bytes = original;
  test::put_u32(bytes, layout.chunk.position + 4, 1000);
  CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + "record: header field at byte 0 claims 1000 bytes"));

  // A message record inside the (uncompressed) chunk whose data runs past the chunk.
  bytes = original;
  const std::size_t message = layout.chunk.data_offset + layout.message_offsets.at(0);
  const uint32_t header_size = static_cast<uint8_t>(bytes[message]) | static_cast<uint8_t>(bytes[message + 1]) << 8;
  test::put_u32(bytes, message + 4 + header_size, 0x00FFFFFF);
  CHECK_THAT(error_of(bytes).what(),
             Contains("bad.bag: byte " + std::to_string(layout.message_offsets[0]) + " of the chunk at byte " +
                      std::to_string(layout.chunk.position) + ": message data record: truncated or bad data length"));

  // An index data record whose count disagrees with its data.
  bytes = original;
  const std::size_t count = test::find_text(bytes, "count=", layout.chunk.data_offset + layout.chunk.compressed_size) + 6;
  test::put_u32(bytes, count, 1000);
  CHECK_THAT(error_of(bytes).what(), Contains("index data record: count 1000 needs 12000 bytes of data"));

  // A chunk info record pointing before the data section, or at its chunk's neighbour.
  bytes = original;
  const std::size_t chunk_pos = test::find_text(bytes, "chunk_pos=") + 10;
  test::put_u32(bytes, chunk_pos, 5);
  CHECK_THAT(error_of(bytes).what(), Contains("chunk info record: chunk_pos 5 lies outside the chunk data"));
  bytes = original;
  test::put_u32(bytes, chunk_pos, static_cast<uint32_t>(layout.chunk.position + 1));
  CHECK_THAT(error_of(bytes).what(), Contains("byte " + std::to_string(layout.chunk.position + 1) + ": "));

  // The bag header's counts disagree with its index.
  bytes = original;
  test::put_u32(bytes, test::find_text(bytes, "conn_count=") + 11, 9);
  CHECK_THAT(error_of(bytes).what(), Contains("bad.bag: byte 13: bag header record: says 9 connections"));
}

TEST_CASE("bad ops", "[rosbag][errors]") {
  const std::string original = bag("ouster_bz2");
  const Layout layout = layout_of("ouster_bz2");
  std::string bytes = original;
  bytes[test::find_text(bytes, "op=\x05", layout.chunk.position) + 3] = '\x09';
  CHECK_THAT(error_of(bytes).what(), Contains("byte " + std::to_string(layout.chunk.position) +
                                              ": record with unknown op 0x09: the chunk info record at byte"));
  // Without the index, the scan meets it.
  test::put_u32(bytes, test::find_text(bytes, "index_pos=") + 10, 0);
  test::put_u32(bytes, test::find_text(bytes, "index_pos=") + 14, 0);
  CHECK_THAT(error_of(bytes).what(), Contains("record with unknown op 0x09: unexpected here"));
  bytes = original;
  bytes.replace(test::find_text(bytes, "op=\x03") + 3, 1, 1, '\x05');
  CHECK_THAT(error_of(bytes).what(), Contains("bad.bag: byte 13: chunk record: expected the bag header record here"));
}

TEST_CASE("unknown compression, corrupt compressed data, wrong sizes", "[rosbag][errors]") {
  for (const char* compression : {"bz2", "lz4"}) {
    const std::string name = std::string("ouster_") + compression;
    INFO(name);
    const std::string original = bag(name);
    const Layout layout = layout_of(name);
    const std::string at_chunk = "bad.bag: byte " + std::to_string(layout.chunk.position) + ": chunk record: ";

    std::string bytes = original;
    bytes[test::find_text(bytes, std::string("compression=") + compression) + 12] = 'x';
    CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + "unknown compression 'x") &&
                                           Contains("(this reader knows none, bz2, lz4)"));

    // Corrupt stream: the frame or stream magic, and bytes in the middle.
    bytes = original;
    bytes[layout.chunk.data_offset] ^= 0x5A;
    CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + compression + " data is corrupt"));
    if (std::string(compression) == "bz2") {
      // bz2 checks its block CRC at the block's end; a corrupt block may first
      // yield more bytes than the chunk holds. Either way: an error, no message.
      bytes = original;
      for (int i = 0; i < 8; ++i) bytes[layout.chunk.data_offset + layout.chunk.compressed_size / 2 + i] ^= 0x33;
      CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + "bz2 data "));
    }

    // The chunk's size field one more and one less than the stream yields.
    const std::size_t size = test::find_text(original, "size=", layout.chunk.position) + 5;
    const auto uncompressed = static_cast<uint32_t>(layout.chunk.uncompressed_size);
    bytes = original;
    test::put_u32(bytes, size, uncompressed + 1);
    CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + compression + " data ends after " +
                                                std::to_string(uncompressed) + " bytes, short of the chunk's size of " +
                                                std::to_string(uncompressed + 1)));
    bytes = original;
    test::put_u32(bytes, size, uncompressed - 1);
    CHECK_THAT(error_of(bytes).what(), Contains(at_chunk + compression + " data yields more than the chunk's size of " +
                                                std::to_string(uncompressed - 1)));
  }
  std::string bytes = bag("ouster_none");
  const Layout layout = layout_of("ouster_none");
  test::put_u32(bytes, test::find_text(bytes, "size=", layout.chunk.position) + 5,
                static_cast<uint32_t>(layout.chunk.uncompressed_size + 4));
  CHECK_THAT(error_of(bytes).what(), Contains("chunk record: uncompressed chunk holds " +
                                              std::to_string(layout.chunk.compressed_size) + " bytes but its size field says"));
}

TEST_CASE("an index that points at the wrong record", "[rosbag][errors]") {
  std::string bytes = bag("ouster_lz4");
  const Layout layout = layout_of("ouster_lz4");
  // The first index data record's first entry: time (8 bytes), then offset.
  const std::size_t count = test::find_text(bytes, "count=", layout.chunk.data_offset + layout.chunk.compressed_size);
  const std::size_t data = count + 6 + 4 + 4;  // count is the last field: its value, the data length
  const uint32_t offset = static_cast<uint8_t>(bytes[data + 8]) | static_cast<uint8_t>(bytes[data + 9]) << 8 |
                          static_cast<uint8_t>(bytes[data + 10]) << 16;
  REQUIRE(std::count(layout.message_offsets.begin(), layout.message_offsets.end(), offset) == 1);
  test::put_u32(bytes, data + 8, offset + 1);
  CHECK_THAT(error_of(bytes).what(), Contains("bad.bag: byte " + std::to_string(offset + 1) + " of the chunk at byte " +
                                              std::to_string(layout.chunk.position) + ": record: "));
  // Another message's record: a message data record, but not the one indexed.
  REQUIRE(layout.message_offsets.size() > 1);
  test::put_u32(bytes, data + 8, layout.message_offsets[0] == offset ? layout.message_offsets[1] : layout.message_offsets[0]);
  CHECK_THAT(error_of(bytes).what(), Contains("message data record: has conn ") && Contains(", the index says conn "));
  test::put_u32(bytes, data + 8, static_cast<uint32_t>(layout.chunk.uncompressed_size));
  CHECK_THAT(error_of(bytes).what(), Contains("index data record: entry 0 points at byte " +
                                              std::to_string(layout.chunk.uncompressed_size) + " of a chunk of"));
}

}  // namespace
}  // namespace flisp::rosbag
