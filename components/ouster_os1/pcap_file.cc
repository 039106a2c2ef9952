#include "components/ouster_os1/pcap_file.h"

#include <fstream>
#include <sstream>

namespace flisp::ouster {

namespace {

constexpr std::size_t kGlobalHeaderBytes = 24;
constexpr std::size_t kRecordHeaderBytes = 16;
// Larger than any link's frame (jumbo frames, loopback's 64 KiB): a bigger
// length is corruption, and must not become a huge allocation.
constexpr uint32_t kMaxRecordBytes = 262144;

uint32_t swap32(uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

bool supported(uint32_t link) {
  switch (static_cast<LinkType>(link)) {
    case LinkType::kNull:
    case LinkType::kEthernet:
    case LinkType::kRaw:
    case LinkType::kLinuxSll:
    case LinkType::kIpv4:
    case LinkType::kLinuxSll2:
      return true;
  }
  return false;
}

std::string hex(uint32_t v) {
  std::ostringstream out;
  out << std::hex << v;
  return out.str();
}

}  // namespace

PcapError::PcapError(const std::string& file, uint64_t offset, const std::string& message)
    : std::runtime_error(file + ": byte " + std::to_string(offset) + ": " + message),
      file_(file),
      offset_(offset),
      message_(message) {}

PcapFile::PcapFile(const std::string& path) : name_(path) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw PcapError(path, 0, "cannot open the capture file");
  in_ = std::move(file);
  read_header();
}

PcapFile::PcapFile(std::unique_ptr<std::istream> in, const std::string& name)
    : in_(std::move(in)), name_(name) {
  read_header();
}

uint32_t PcapFile::u32(const uint8_t* at) const {
  uint32_t v = static_cast<uint32_t>(at[0]) | static_cast<uint32_t>(at[1]) << 8 |
               static_cast<uint32_t>(at[2]) << 16 | static_cast<uint32_t>(at[3]) << 24;
  return swapped_ ? swap32(v) : v;
}

void PcapFile::read_header() {
  uint8_t header[kGlobalHeaderBytes];
  in_->read(reinterpret_cast<char*>(header), sizeof header);
  const auto got = static_cast<std::size_t>(in_->gcount());
  if (got < 4) throw PcapError(name_, 0, "not a pcap file: shorter than its magic number");
  const uint32_t magic = u32(header);
  if (magic == 0xa1b2c3d4u || magic == 0xa1b23c4du) {
    swapped_ = false;
  } else if (magic == 0xd4c3b2a1u || magic == 0x4d3cb2a1u) {
    swapped_ = true;
  } else if (magic == 0x0a0d0d0au) {
    throw PcapError(name_, 0,
                    "a pcapng file; only classic pcap is read (convert: editcap -F pcap in out)");
  } else {
    throw PcapError(name_, 0, "not a pcap file: magic number 0x" + hex(magic));
  }
  nanosecond_ = magic == 0xa1b23c4du || magic == 0x4d3cb2a1u;
  if (got < kGlobalHeaderBytes) {
    throw PcapError(name_, got,
                    "the global header is truncated (" + std::to_string(got) + " of 24 bytes)");
  }
  const uint32_t version = (swapped_ ? (header[4] << 8 | header[5]) : (header[5] << 8 | header[4]));
  if (version != 2) {
    throw PcapError(name_, 4, "pcap major version " + std::to_string(version) + ", expected 2");
  }
  snaplen_ = u32(header + 16);
  // The upper bits carry the FCS length (pcap spec); the link type is the low 16.
  const uint32_t link = u32(header + 20) & 0xFFFFu;
  if (!supported(link)) {
    throw PcapError(name_, 20,
                    "link type " + std::to_string(link) +
                        " is not read (Ethernet 1, Linux cooked 113 and 276, raw IP 101 and 228, "
                        "BSD loopback 0)");
  }
  link_type_ = static_cast<LinkType>(link);
  offset_ = kGlobalHeaderBytes;
}

bool PcapFile::next(PcapRecord& record) {
  uint8_t header[kRecordHeaderBytes];
  in_->read(reinterpret_cast<char*>(header), sizeof header);
  const auto got = static_cast<std::size_t>(in_->gcount());
  if (got == 0) return false;
  if (got < kRecordHeaderBytes) {
    throw PcapError(name_, offset_,
                    "truncated record header (" + std::to_string(got) +
                        " of 16 bytes): the capture ends mid-record");
  }
  const uint32_t seconds = u32(header);
  const uint32_t fraction = u32(header + 4);
  const uint32_t captured = u32(header + 8);
  const uint32_t original = u32(header + 12);
  if (fraction >= (nanosecond_ ? 1000000000u : 1000000u)) {
    throw PcapError(name_, offset_ + 4,
                    "record timestamp fraction " + std::to_string(fraction) + " is not below 1 " +
                        (nanosecond_ ? "s in ns" : "s in us"));
  }
  if (captured > kMaxRecordBytes) {
    throw PcapError(name_, offset_ + 8,
                    "record of " + std::to_string(captured) + " captured bytes (at most " +
                        std::to_string(kMaxRecordBytes) + " are plausible): the file is corrupt");
  }
  record.offset = offset_;
  record.timestamp_ns = static_cast<int64_t>(seconds) * 1000000000 +
                        static_cast<int64_t>(fraction) * (nanosecond_ ? 1 : 1000);
  record.original_length = original;
  record.data.resize(captured);
  in_->read(reinterpret_cast<char*>(record.data.data()), captured);
  const auto data_got = static_cast<uint32_t>(in_->gcount());
  if (data_got < captured) {
    throw PcapError(name_, offset_ + kRecordHeaderBytes,
                    "truncated record: " + std::to_string(data_got) + " of " +
                        std::to_string(captured) + " bytes; the capture ends mid-record");
  }
  offset_ += kRecordHeaderBytes + captured;
  return true;
}

}  // namespace flisp::ouster
