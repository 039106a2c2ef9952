#include "tests/recording/mcap_test_files.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "components/recording/mcap_writer.h"

namespace flisp::recording::test {

std::vector<TestMessage> test_messages(std::size_t count) {
  std::vector<TestMessage> messages;
  for (std::size_t i = 0; i < count; ++i) {
    TestMessage m;
    m.channel = static_cast<uint16_t>(i % 3 == 0 ? 1 : 0);
    m.log_time = 1'000'000'000 + 1'000'000 * i;
    m.publish_time = m.log_time - 500;
    // A CDR little-endian encapsulation header, then a size that varies.
    m.data = {0x00, 0x01, 0x00, 0x00};
    for (std::size_t b = 0; b < 16 + (i * 37) % 700; ++b) m.data.push_back(static_cast<uint8_t>(i * 7 + b));
    messages.push_back(std::move(m));
  }
  return messages;
}

void write_test_file(const std::string& path, mcap::Compression compression,
                     const std::vector<TestMessage>& messages, uint64_t chunk_size) {
  mcap::McapWriterOptions options;
  options.compression = compression;
  options.chunk_size = chunk_size;
  mcap::McapWriter writer(path, options);
  const uint16_t points = writer.add_schema("test::Points", "omgidl", "module test { struct Points { sequence<octet> data; }; };");
  const uint16_t pose = writer.add_schema("test::Pose", "omgidl", "module test { struct Pose { double x; }; };");
  writer.add_channel(points, "a/points", "cdr", {{"dds_type_name", "test::Points#00"}});
  writer.add_channel(pose, "b/pose", "cdr", {});
  uint32_t sequence = 0;
  for (const TestMessage& m : messages) {
    writer.write_message(m.channel, sequence++, m.log_time, m.publish_time, m.data.data(), m.data.size());
  }
  writer.add_metadata("test", {{"key", "value"}});
  writer.close();
}

std::vector<uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace flisp::recording::test
