// Writes the MCAP fuzz seed corpus (tests/fuzz/mcap_corpus/): small files of
// our writer in every compression, one cut where a killed recorder leaves it,
// one without messages. Not built by default:
//   cmake --build build --target mcap_make_corpus && build/tests/fuzz/mcap_make_corpus DIR
#include <filesystem>
#include <iostream>
#include <string>

#include "components/recording/mcap_writer.h"

namespace {

using namespace flisp::recording::mcap;

void write(const std::string& path, Compression compression, int messages, uint64_t chunk_size) {
  McapWriterOptions options;
  options.compression = compression;
  options.chunk_size = chunk_size;
  McapWriter writer(path, options);
  const uint16_t schema = writer.add_schema("demo::Pose", "omgidl", "module demo { struct Pose { double x; }; };");
  writer.add_channel(schema, "ugv/pose", "cdr", {{"dds_type_name", "demo::Pose#0011"}});
  writer.add_channel(0, "raw", "cdr", {});
  for (int i = 0; i < messages; ++i) {
    std::vector<uint8_t> data{0x00, 0x01, 0x00, 0x00};
    for (int b = 0; b < 8 + i % 5; ++b) data.push_back(static_cast<uint8_t>(i + b));
    writer.write_message(static_cast<uint16_t>(i % 2), static_cast<uint32_t>(i), 1000 + 10 * static_cast<uint64_t>(i),
                         995 + 10 * static_cast<uint64_t>(i), data.data(), data.size());
  }
  writer.add_metadata("flisp.topic_counts", {{"ugv/pose", "received=1 written=1 dropped=0 in_file=1"}});
  writer.close();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mcap_make_corpus DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  write(dir + "/none.mcap", Compression::kNone, 12, 150);
  write(dir + "/zstd.mcap", Compression::kZstd, 12, 150);
  write(dir + "/lz4.mcap", Compression::kLz4, 12, 150);
  write(dir + "/empty.mcap", Compression::kZstd, 0, 150);
  // Cut inside its last chunk, as a SIGKILL can leave it.
  write(dir + "/cut.mcap", Compression::kNone, 12, 150);
  const auto size = std::filesystem::file_size(dir + "/cut.mcap");
  std::filesystem::resize_file(dir + "/cut.mcap", size / 2);
  std::cout << "wrote 5 files to " << dir << "\n";
  return 0;
}
