// `flisp record --recover`'s library: a file cut where a killed writer leaves
// it keeps every complete chunk, drops a cut-off last chunk, says how many of
// its messages were seen, and reads back (ours and @mcap/core) afterwards.
#include <catch2/catch.hpp>

#include <filesystem>

#include "components/recording/mcap_reader.h"
#include "components/recording/mcap_recover.h"
#include "components/recording/mcap_source.h"
#include "tests/recording/independent_check.h"
#include "tests/recording/mcap_test_files.h"
#include "tests/support/child_process.h"

using namespace flisp::recording;

namespace {

std::size_t count_messages(const std::string& path) {
  auto source = open_mcap_source(path);
  RecordedMessage m;
  std::size_t n = 0;
  while (source->next(m)) ++n;
  return n;
}

}  // namespace

TEST_CASE("recovery keeps the complete chunks of a cut file") {
  const auto compression = GENERATE(mcap::Compression::kNone, mcap::Compression::kZstd, mcap::Compression::kLz4);
  const std::string dir = flisp::test::make_temp_dir("mcap-recover");
  const std::string good = dir + "/good.mcap";
  const std::string cut = dir + "/cut.mcap";
  const auto messages = test::test_messages(400);
  test::write_test_file(good, compression, messages, 8192);
  const auto bytes = test::read_bytes(good);
  std::vector<mcap::ChunkIndex> chunks;
  {
    mcap::McapReader reader(good);
    chunks = reader.summary().chunk_indexes;
  }
  REQUIRE(chunks.size() >= 4);
  // Messages in the first k chunks, from their message indexes' times.
  auto messages_before = [&](std::size_t k) {
    std::size_t n = 0;
    for (const auto& m : messages) n += m.log_time <= chunks[k - 1].message_end_time ? 1 : 0;
    return n;
  };
  auto write_cut = [&](uint64_t size) {
    test::write_bytes(cut, std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(size)));
  };

  SECTION("cut inside the third chunk") {
    write_cut(chunks[2].chunk_start_offset + chunks[2].chunk_length / 2);
    const mcap::RecoverReport report = mcap::recover_mcap(cut, cut);
    CHECK(report.chunks_kept == 2);
    CHECK(report.messages_kept == messages_before(2));
    CHECK(report.dropped_a_chunk);
    CHECK(report.bytes_dropped == chunks[2].chunk_length / 2);
    CHECK_THAT(report.stopped_because, Catch::Contains("ends inside a Chunk record"));
    // Half a chunk's start decodes to some of its messages (lz4 and zstd
    // decode block by block: at least none, never more than the chunk held).
    const std::size_t in_chunk = messages_before(3) - messages_before(2);
    CHECK(report.messages_lost_at_least <= in_chunk);
    if (compression == mcap::Compression::kNone) CHECK(report.messages_lost_at_least > 0);
    CHECK(count_messages(cut) == messages_before(2));
    test::check_with_mcap_core(cut);
  }
  SECTION("cut after the last chunk's message indexes (DataEnd never written)") {
    const auto& last = chunks.back();
    write_cut(last.chunk_start_offset + last.chunk_length + last.message_index_length);
    const std::string out = dir + "/out.mcap";
    const mcap::RecoverReport report = mcap::recover_mcap(cut, out);
    CHECK(report.chunks_kept == chunks.size());
    CHECK(report.messages_kept == messages.size());
    CHECK_FALSE(report.dropped_a_chunk);
    CHECK(report.messages_lost_at_least == 0);
    CHECK(report.metadata_kept == 1);
    CHECK(count_messages(out) == messages.size());
    CHECK(std::filesystem::exists(cut));  // the input is left alone
  }
  SECTION("cut inside the summary: the data section is whole") {
    write_cut(bytes.size() - 40);
    const mcap::RecoverReport report = mcap::recover_mcap(cut, cut);
    CHECK(report.had_data_end);
    CHECK(report.messages_kept == messages.size());
    CHECK(report.bytes_dropped == 0);
    CHECK(count_messages(cut) == messages.size());
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("recovery rebuilds a damaged summary") {
  const std::string dir = flisp::test::make_temp_dir("mcap-recover-summary");
  const std::string path = dir + "/summary.mcap";
  test::write_test_file(path, mcap::Compression::kZstd, test::test_messages(200), 8192);
  auto bytes = test::read_bytes(path);
  bytes[bytes.size() - 60] ^= 0x01;  // inside the summary: its CRC no longer matches
  test::write_bytes(path, bytes);
  CHECK_THROWS_WITH(mcap::McapReader(path), Catch::Contains("summary CRC mismatch"));
  const mcap::RecoverReport report = mcap::recover_mcap(path, path);
  CHECK(report.had_data_end);
  CHECK(report.messages_kept == 200);
  CHECK(count_messages(path) == 200);
  std::filesystem::remove_all(dir);
}

TEST_CASE("recovery refuses what is not MCAP and stops at a corrupt chunk") {
  const std::string dir = flisp::test::make_temp_dir("mcap-recover-bad");
  test::write_bytes(dir + "/x.mcap", std::vector<uint8_t>(64, 0));
  CHECK_THROWS_AS(mcap::recover_mcap(dir + "/x.mcap", dir + "/y.mcap"), mcap::McapError);

  const std::string path = dir + "/crc.mcap";
  test::write_test_file(path, mcap::Compression::kNone, test::test_messages(400), 8192);
  std::vector<mcap::ChunkIndex> chunks;
  {
    mcap::McapReader reader(path);
    chunks = reader.summary().chunk_indexes;
  }
  auto bytes = test::read_bytes(path);
  bytes[chunks[1].chunk_start_offset + 200] ^= 0x10;
  test::write_bytes(path, bytes);
  const mcap::RecoverReport report = mcap::recover_mcap(path, dir + "/fixed.mcap");
  CHECK(report.chunks_kept == 1);
  CHECK_THAT(report.stopped_because, Catch::Contains("CRC mismatch"));
  CHECK(count_messages(dir + "/fixed.mcap") == report.messages_kept);
  std::filesystem::remove_all(dir);
}
