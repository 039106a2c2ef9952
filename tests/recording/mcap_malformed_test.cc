// Malformed MCAP files: each gives a McapError (never a crash or another
// exception) that names the file, the offset and the record at fault.
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

#include "components/recording/mcap_format.h"
#include "components/recording/mcap_info.h"
#include "components/recording/mcap_reader.h"
#include "components/recording/mcap_source.h"
#include "tests/recording/mcap_test_files.h"
#include "tests/support/child_process.h"

using namespace flisp::recording;
using mcap::McapError;

namespace {

struct Fixture {
  Fixture() : dir(flisp::test::make_temp_dir("mcap-malformed")), good(dir + "/good.mcap"), bad(dir + "/bad.mcap") {}
  ~Fixture() { std::filesystem::remove_all(dir); }
  std::vector<uint8_t> make(mcap::Compression compression, std::size_t messages = 60) {
    test::write_test_file(good, compression, test::test_messages(messages), 2048);
    return test::read_bytes(good);
  }
  std::string dir, good, bad;
};

// Reads everything a user can ask of the file; returns the McapError's text.
std::string read_all_error(const std::string& path) {
  try {
    mcap::McapReader reader(path);
    reader.scan([&](const mcap::RecordView& r) {
      if (r.opcode == static_cast<uint8_t>(mcap::Op::kChunk)) {
        reader.for_each_chunk_record(reader.chunk_records(*r.content, r.offset), r.offset,
                                     [](uint8_t, uint64_t, mcap::ByteCursor&) {});
      }
    });
    auto source = open_mcap_source(path);
    RecordedMessage m;
    while (source->next(m)) {
    }
  } catch (const McapError& error) {
    return error.what();
  }
  return "";
}

uint64_t first_chunk_offset(const std::string& path) {
  mcap::McapReader reader(path);
  return reader.summary().chunk_indexes.at(0).chunk_start_offset;
}

uint64_t summary_start(const std::vector<uint8_t>& bytes) {
  uint64_t v = 0;
  const std::size_t at = bytes.size() - mcap::kFooterAndMagicSize + mcap::kRecordPrefixSize;
  for (int i = 7; i >= 0; --i) v = (v << 8) | bytes[at + static_cast<std::size_t>(i)];
  return v;
}

}  // namespace

TEST_CASE("a file truncated at any byte gives a McapError, never a crash") {
  Fixture f;
  const auto bytes = f.make(mcap::Compression::kZstd, 30);
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    test::write_bytes(f.bad, std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(size)));
    const std::string error = read_all_error(f.bad);
    INFO("truncated to " << size << " of " << bytes.size() << " bytes");
    REQUIRE_THAT(error, Catch::StartsWith(f.bad + ": offset "));
  }
}

TEST_CASE("truncations name the region they cut") {
  Fixture f;
  const auto bytes = f.make(mcap::Compression::kLz4);
  const uint64_t chunk = first_chunk_offset(f.good);
  auto cut = [&](std::size_t size) {
    test::write_bytes(f.bad, std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(size)));
    return read_all_error(f.bad);
  };
  CHECK_THAT(cut(0), Catch::Contains("shorter than the MCAP magic"));
  CHECK_THAT(cut(12), Catch::Contains("offset 8: Header: needs"));
  CHECK_THAT(cut(chunk + 20), Catch::Contains("offset " + std::to_string(chunk) + ": the file ends inside a Chunk record"));
  CHECK_THAT(cut(chunk + 20), Catch::Contains("flisp record --recover"));
  CHECK_THAT(cut(chunk + 5), Catch::Contains("the file ends inside a record's opcode and length"));
  // Without the trailing magic the summary is ignored and the scan finds the cut.
  CHECK_THAT(cut(bytes.size() - 1), Catch::Contains("no summary to index the messages by"));
  mcap::McapReader reader(f.bad);
  CHECK_FALSE(reader.has_summary());
  CHECK_THAT(reader.missing_summary_reason(), Catch::Contains("does not end with the MCAP magic"));
  CHECK_THAT(read_mcap_info(f.bad, false).notes.at(0), Catch::Contains("no summary"));
}

TEST_CASE("bad CRCs are refused and named") {
  Fixture f;
  auto bytes = f.make(mcap::Compression::kNone);
  const uint64_t chunk = first_chunk_offset(f.good);

  SECTION("a chunk's records") {
    bytes[chunk + 100] ^= 0x40;  // inside the uncompressed records
    test::write_bytes(f.bad, bytes);
    const std::string error = read_all_error(f.bad);
    CHECK_THAT(error, Catch::Contains("offset " + std::to_string(chunk) + ": Chunk: CRC mismatch"));
  }
  SECTION("the data section (DataEnd)") {
    const uint64_t data_end = summary_start(bytes) - 13;
    REQUIRE(bytes[data_end] == static_cast<uint8_t>(mcap::Op::kDataEnd));
    bytes[data_end + 9] ^= 1;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad),
               Catch::Contains("offset " + std::to_string(data_end) + ": DataEnd: data section CRC mismatch"));
  }
  SECTION("the summary (Footer)") {
    bytes[summary_start(bytes) + 20] ^= 1;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad), Catch::Contains(": Footer: summary CRC mismatch"));
  }
}

TEST_CASE("bad lengths, opcodes and compressions are refused and named") {
  Fixture f;
  SECTION("a record length past the end of the file") {
    auto bytes = f.make(mcap::Compression::kZstd);
    const uint64_t chunk = first_chunk_offset(f.good);
    bytes[chunk + 6] = 0x7F;  // the length's high bytes
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad), Catch::Contains("offset " + std::to_string(chunk) + ": "));
  }
  SECTION("a field length past its record") {
    auto bytes = f.make(mcap::Compression::kZstd);
    // The Header's profile string length.
    bytes[mcap::kMagicSize + 9 + 3] = 0x10;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad), Catch::Contains("offset 17: Header: field 'profile' needs"));
  }
  SECTION("opcode 0 and unknown MCAP opcodes") {
    auto bytes = f.make(mcap::Compression::kZstd);
    const uint64_t chunk = first_chunk_offset(f.good);
    bytes[chunk] = 0x00;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad), Catch::Contains("opcode 0x00 is not a valid record"));
    bytes[chunk] = 0x50;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad),
               Catch::Contains("offset " + std::to_string(chunk) + ": opcode 0x50: unknown opcode"));
  }
  SECTION("an unknown compression") {
    auto bytes = f.make(mcap::Compression::kZstd);
    const uint64_t chunk = first_chunk_offset(f.good);
    // The compression string follows opcode, length, 3 x u64, u32 and its u32 length.
    const std::size_t name = chunk + 9 + 24 + 4 + 4;
    REQUIRE(std::memcmp(&bytes[name], "zstd", 4) == 0);
    bytes[name + 3] = 'x';
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad),
               Catch::Contains("offset " + std::to_string(chunk) + ": Chunk: unsupported compression 'zstx'"));
  }
  SECTION("corrupt compressed data") {
    auto bytes = f.make(mcap::Compression::kLz4);
    const uint64_t chunk = first_chunk_offset(f.good);
    for (std::size_t i = 0; i < 40; ++i) bytes[chunk + 9 + 24 + 4 + 4 + 3 + 8 + 10 + i] ^= 0xA5;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad), Catch::Contains("offset " + std::to_string(chunk) + ": Chunk: lz4"));
  }
  SECTION("not MCAP at all") {
    test::write_bytes(f.bad, std::vector<uint8_t>(100, 'x'));
    CHECK_THAT(read_all_error(f.bad), Catch::Contains("offset 0: not an MCAP file"));
  }
  SECTION("a footer whose summary_start points outside the file") {
    auto bytes = f.make(mcap::Compression::kNone);
    bytes[bytes.size() - mcap::kFooterAndMagicSize + 9 + 6] = 0x01;
    test::write_bytes(f.bad, bytes);
    CHECK_THAT(read_all_error(f.bad), Catch::Contains(": Footer: summary_start"));
  }
}
