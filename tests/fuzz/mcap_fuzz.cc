// Fuzz target for the MCAP reader (components/recording): bytes -> a file ->
// McapReader's scan with every chunk decompressed and walked, `flisp info`'s
// reader (summary and --verify), the MessageSource (all messages, seek), and
// recovery. libFuzzer's entry point; built with clang (FLISP_FUZZ=ON) or with
// fuzz_driver.cc's standalone main (ctest fuzz_mcap_short).
//
// Acceptable: a McapError. Anything else thrown reaches the driver (a failure);
// these abort: a source whose log times go backwards, or a recovered file that
// does not read back with the messages recovery says it kept.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "components/recording/mcap_compression.h"
#include "components/recording/mcap_info.h"
#include "components/recording/mcap_reader.h"
#include "components/recording/mcap_recover.h"
#include "components/recording/mcap_source.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

// How far the last input got, for the standalone driver's statistics.
enum Outcome : int {
  kRejected,  ///< McapReader refused it at open (magic, Header, summary)
  kRefused,   ///< opened; a McapError later (a record, a chunk, a CRC)
  kRead       ///< every message read by the source
};
int g_outcome = kRejected;

}  // namespace

const flisp::fuzz::FuzzTarget& flisp::fuzz::fuzz_target() {
  static const FuzzTarget target{"mcap_fuzz_driver",
                                 "mcap_fuzz_crash.mcap",
                                 {"rejected at open", "refused later", "read whole"},
                                 &g_outcome};
  return target;
}

namespace {

using namespace flisp::recording;

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "mcap_fuzz: %s\n", what.c_str());
  std::abort();
}

const std::string& input_path() {
  static const std::string path = "/tmp/mcap_fuzz_" + std::to_string(::getpid()) + ".mcap";
  return path;
}

void remove_input_files() {
  std::remove(input_path().c_str());
  std::remove((input_path() + ".recovered").c_str());
}

void walk_data_section(mcap::McapReader& reader) {
  reader.scan(
      [&](const mcap::RecordView& r) {
        if (r.opcode != static_cast<uint8_t>(mcap::Op::kChunk)) return;
        reader.for_each_chunk_record(reader.chunk_records(*r.content, r.offset), r.offset,
                                     [](uint8_t op, uint64_t, mcap::ByteCursor& in) {
                                       if (op == static_cast<uint8_t>(mcap::Op::kMessage)) mcap::decode_message_header(in);
                                       if (op == static_cast<uint8_t>(mcap::Op::kChannel)) mcap::decode_channel(in);
                                       if (op == static_cast<uint8_t>(mcap::Op::kSchema)) mcap::decode_schema(in);
                                     });
      },
      !reader.has_summary());
}

void read_source(const std::string& path) {
  auto source = open_mcap_source(path);
  RecordedMessage m;
  int64_t last = INT64_MIN;
  while (source->next(m)) {
    if (m.log_time_ns < last) fail("log times go backwards");
    if (m.topic_index >= source->topics().size()) fail("topic index out of range");
    last = m.log_time_ns;
  }
  source->seek((source->start_time_ns() / 2) + (source->end_time_ns() / 2));
  if (source->next(m) && m.log_time_ns < (source->start_time_ns() / 2) + (source->end_time_ns() / 2)) {
    fail("seek went before the time asked");
  }
}

void check_recovery(const std::string& path) {
  const std::string out = path + ".recovered";
  const mcap::RecoverReport report = mcap::recover_mcap(path, out);
  try {
    const RecordingInfo info = read_mcap_info(out, true);
    if (info.message_count != report.messages_kept) {
      fail("recovered file holds " + std::to_string(info.message_count) + " messages, recovery kept " +
           std::to_string(report.messages_kept));
    }
  } catch (const mcap::McapError& error) {
    fail(std::string("the recovered file does not read back: ") + error.what());
  }
  std::remove(out.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Corrupt sizes must not allocate much: the corpus's chunks are a few KB.
  mcap::set_max_uncompressed_chunk_bytes(std::uint64_t{16} << 20);
  g_outcome = kRejected;
  const std::string& path = input_path();
  // Registered after `path` exists, so it runs before `path` is destroyed.
  static const bool cleanup_registered = std::atexit(remove_input_files) == 0;
  (void)cleanup_registered;
  {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (file == nullptr) fail("cannot write " + path);
    if (size > 0 && std::fwrite(data, 1, size, file) != size) fail("cannot write " + path);
    std::fclose(file);
  }
  try {
    check_recovery(path);  // whatever follows a valid Header, its result must read back
  } catch (const mcap::McapError&) {
    // not MCAP at all (magic, Header)
  }
  try {
    mcap::McapReader reader(path);
  } catch (const mcap::McapError&) {
    return 0;
  }
  g_outcome = kRefused;
  try {
    mcap::McapReader reader(path);
    walk_data_section(reader);
    read_mcap_info(path, false);
    read_mcap_info(path, true);
    read_source(path);
  } catch (const mcap::McapError&) {
    return 0;
  }
  g_outcome = kRead;
  return 0;
}
