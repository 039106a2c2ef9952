#include "components/rosbag/chunk_decompress.h"

#include <bzlib.h>
#include <lz4frame.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <memory>

namespace flisp::rosbag {

namespace {

// Output grows in steps of at most this, so that a lying uncompressed size
// costs at most one step of unused memory.
constexpr std::size_t kGrowthStep = 16 << 20;

std::size_t next_capacity(std::size_t current, uint64_t limit) {
  const uint64_t grown = current + std::min<uint64_t>(std::max<std::size_t>(current, 64 << 10), kGrowthStep);
  return static_cast<std::size_t>(std::min<uint64_t>(grown, limit));
}

[[noreturn]] void fail_size(const BagLocation& where, const std::string& compression,
                            uint64_t produced, uint64_t expected, bool more) {
  throw BagError(where, compression + " data " + (more ? "yields more than " : "ends after ") +
                            (more ? "" : std::to_string(produced) + " bytes, short of ") +
                            "the chunk's size of " + std::to_string(expected) + " bytes");
}

// Where the next output goes: the free part of `out` (grown first when full
// and below `expected`), or a 1-byte probe once `expected` bytes are out, which
// any further byte of output lands in (a stream longer than its chunk's size).
struct OutputWindow {
  uint8_t* data;
  std::size_t size;
  bool probe;
};

OutputWindow window(std::vector<uint8_t>& out, std::size_t out_pos, uint64_t expected, uint8_t& probe) {
  if (out_pos == out.size() && out.size() < expected) out.resize(next_capacity(out.size(), expected));
  if (out_pos < out.size()) return {out.data() + out_pos, out.size() - out_pos, false};
  return {&probe, 1, true};
}

std::vector<uint8_t> decompress_bz2(const uint8_t* data, std::size_t size, uint64_t expected,
                                    const BagLocation& where) {
  bz_stream stream{};
  if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) throw BagError(where, "cannot start bz2");
  std::unique_ptr<bz_stream, int (*)(bz_stream*)> guard(&stream, BZ2_bzDecompressEnd);
  std::vector<uint8_t> out;
  std::size_t in_pos = 0;
  std::size_t out_pos = 0;
  uint8_t probe = 0;
  while (true) {
    const OutputWindow to = window(out, out_pos, expected, probe);
    stream.next_in = const_cast<char*>(reinterpret_cast<const char*>(data + in_pos));
    stream.avail_in = static_cast<unsigned>(std::min<std::size_t>(size - in_pos, UINT_MAX));
    stream.next_out = reinterpret_cast<char*>(to.data);
    stream.avail_out = static_cast<unsigned>(std::min<std::size_t>(to.size, UINT_MAX));
    const unsigned in_before = stream.avail_in;
    const unsigned out_before = stream.avail_out;
    const int code = BZ2_bzDecompress(&stream);
    if (code != BZ_OK && code != BZ_STREAM_END) {
      throw BagError(where, "bz2 data is corrupt (libbz2 error " + std::to_string(code) + ")");
    }
    const std::size_t consumed = in_before - stream.avail_in;
    const std::size_t produced = out_before - stream.avail_out;
    if (to.probe && produced > 0) fail_size(where, "bz2", out_pos + produced, expected, true);
    in_pos += consumed;
    out_pos += to.probe ? 0 : produced;
    if (code == BZ_STREAM_END) break;
    if (consumed == 0 && produced == 0) fail_size(where, "bz2", out_pos, expected, false);
  }
  if (out_pos != expected) fail_size(where, "bz2", out_pos, expected, false);
  if (in_pos != size) {
    throw BagError(where, "bz2 stream ends " + std::to_string(size - in_pos) +
                              " bytes before the chunk's data does");
  }
  out.resize(out_pos);
  return out;
}

std::vector<uint8_t> decompress_lz4(const uint8_t* data, std::size_t size, uint64_t expected,
                                    const BagLocation& where) {
  LZ4F_dctx* context = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION))) {
    throw BagError(where, "cannot start lz4");
  }
  std::unique_ptr<LZ4F_dctx, LZ4F_errorCode_t (*)(LZ4F_dctx*)> guard(context, LZ4F_freeDecompressionContext);
  std::vector<uint8_t> out;
  std::size_t in_pos = 0;
  std::size_t out_pos = 0;
  uint8_t probe = 0;
  while (true) {
    const OutputWindow to = window(out, out_pos, expected, probe);
    std::size_t produced = to.size;
    std::size_t consumed = size - in_pos;
    const std::size_t hint = LZ4F_decompress(context, to.data, &produced, data + in_pos, &consumed, nullptr);
    if (LZ4F_isError(hint)) {
      throw BagError(where, std::string("lz4 data is corrupt (") + LZ4F_getErrorName(hint) + ")");
    }
    if (to.probe && produced > 0) fail_size(where, "lz4", out_pos + produced, expected, true);
    in_pos += consumed;
    out_pos += to.probe ? 0 : produced;
    if (hint == 0) break;  // the frame is complete
    if (consumed == 0 && produced == 0) fail_size(where, "lz4", out_pos, expected, false);
  }
  if (out_pos != expected) fail_size(where, "lz4", out_pos, expected, false);
  if (in_pos != size) {
    throw BagError(where, "lz4 frame ends " + std::to_string(size - in_pos) +
                              " bytes before the chunk's data does");
  }
  out.resize(out_pos);
  return out;
}

}  // namespace

bool known_compression(const std::string& name) {
  return name == "none" || name == "bz2" || name == "lz4";
}

std::vector<uint8_t> decompress_chunk(const std::string& compression, const uint8_t* data,
                                      std::size_t size, uint64_t uncompressed_size,
                                      const BagLocation& where) {
  if (compression == "bz2") return decompress_bz2(data, size, uncompressed_size, where);
  if (compression == "lz4") return decompress_lz4(data, size, uncompressed_size, where);
  throw BagError(where, "unknown compression '" + compression + "' (this reader knows none, bz2, lz4)");
}

}  // namespace flisp::rosbag
