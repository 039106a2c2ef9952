// Classic libpcap capture files (tcpdump -w): the global header, then records
// of (timestamp, captured length, original length, bytes). Both byte orders,
// microsecond (magic a1b2c3d4) and nanosecond (a1b23c4d) timestamps. pcapng is
// refused with a hint to convert it. Records are read one at a time, so a
// capture of any size streams.
//
// A malformed capture throws PcapError naming the file and the byte offset;
// records read before it stay read (the caller keeps what it got).
#pragma once

#include <cstdint>
#include <istream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace flisp::ouster {

/// What is wrong with a capture; what() is "<file>: byte <offset>: <message>".
class PcapError : public std::runtime_error {
 public:
  PcapError(const std::string& file, uint64_t offset, const std::string& message);
  const std::string& file() const { return file_; }
  uint64_t offset() const { return offset_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  uint64_t offset_;
  std::string message_;
};

/// Link-layer header types (tcpdump.org/linktypes.html) the UDP extractor reads.
enum class LinkType : uint32_t {
  kNull = 0,         ///< BSD loopback: 4-byte address family in the writer's byte order
  kEthernet = 1,     ///< Ethernet II, optionally 802.1Q tagged
  kRaw = 101,        ///< raw IP
  kLinuxSll = 113,   ///< Linux cooked capture v1 (tcpdump -i any)
  kIpv4 = 228,       ///< raw IPv4
  kLinuxSll2 = 276,  ///< Linux cooked capture v2
};

struct PcapRecord {
  int64_t timestamp_ns = 0;
  uint32_t original_length =
      0;                ///< on the wire; more than data.size() when cut by the snapshot length
  uint64_t offset = 0;  ///< of the record header in the file
  std::vector<uint8_t> data;
};

class PcapFile {
 public:
  /// Opens and checks the global header; throws PcapError (also when the file does not open).
  explicit PcapFile(const std::string& path);
  /// A capture in memory (tests, fuzzing); `name` stands for the file in errors.
  PcapFile(std::unique_ptr<std::istream> in, const std::string& name);

  /// The next record; false at the end of the file. Throws PcapError on a
  /// truncated or impossible record.
  bool next(PcapRecord& record);

  LinkType link_type() const { return link_type_; }
  bool nanosecond() const { return nanosecond_; }
  bool big_endian() const { return swapped_; }
  uint32_t snapshot_length() const { return snaplen_; }
  const std::string& name() const { return name_; }

 private:
  void read_header();
  uint32_t u32(const uint8_t* at) const;

  std::unique_ptr<std::istream> in_;
  std::string name_;
  uint64_t offset_ = 0;
  bool swapped_ = false;
  bool nanosecond_ = false;
  uint32_t snaplen_ = 0;
  LinkType link_type_ = LinkType::kEthernet;
};

}  // namespace flisp::ouster
