#include "components/recording/mcap_compression.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <stdexcept>

namespace flisp::recording::mcap {

namespace {

std::atomic<uint64_t> max_chunk_bytes{uint64_t{4} << 30};

struct Lz4Decompressor {
  Lz4Decompressor() {
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      throw std::runtime_error("cannot create an LZ4 decompression context");
    }
  }
  ~Lz4Decompressor() { LZ4F_freeDecompressionContext(ctx); }
  LZ4F_dctx* ctx = nullptr;
};

struct ZstdStream {
  ZstdStream() : ctx(ZSTD_createDStream()) {
    if (ctx == nullptr) throw std::runtime_error("cannot create a zstd decompression context");
  }
  ~ZstdStream() { ZSTD_freeDStream(ctx); }
  ZSTD_DStream* ctx;
};

// Decodes into `out` (sized to the expected size) until input or output ends;
// returns the bytes produced, and in `error` the library's complaint if any.
std::size_t lz4_decode(const uint8_t* data, std::size_t size, std::vector<uint8_t>& out, std::string& error,
                       bool& finished) {
  Lz4Decompressor d;
  std::size_t produced = 0;
  std::size_t consumed = 0;
  finished = false;
  while (consumed < size) {
    std::size_t out_size = out.size() - produced;
    std::size_t in_size = size - consumed;
    const std::size_t hint =
        LZ4F_decompress(d.ctx, out.data() + produced, &out_size, data + consumed, &in_size, nullptr);
    if (LZ4F_isError(hint)) {
      error = LZ4F_getErrorName(hint);
      break;
    }
    produced += out_size;
    consumed += in_size;
    if (hint == 0) {
      finished = true;
      break;
    }
    if (in_size == 0 && out_size == 0) {
      error = "the data decodes to more bytes than the chunk's uncompressed_size";
      break;
    }
  }
  return produced;
}

std::size_t zstd_decode(const uint8_t* data, std::size_t size, std::vector<uint8_t>& out, std::string& error,
                        bool& finished) {
  ZstdStream d;
  ZSTD_inBuffer in{data, size, 0};
  ZSTD_outBuffer o{out.data(), out.size(), 0};
  finished = false;
  while (in.pos < in.size) {
    const std::size_t before_in = in.pos;
    const std::size_t before_out = o.pos;
    const std::size_t hint = ZSTD_decompressStream(d.ctx, &o, &in);
    if (ZSTD_isError(hint)) {
      error = ZSTD_getErrorName(hint);
      break;
    }
    if (hint == 0) {
      finished = true;
      break;
    }
    if (in.pos == before_in && o.pos == before_out) {
      error = "the data decodes to more bytes than the chunk's uncompressed_size";
      break;
    }
  }
  return o.pos;
}

}  // namespace

void set_max_uncompressed_chunk_bytes(uint64_t bytes) { max_chunk_bytes = bytes; }

std::string compression_name(Compression compression) {
  switch (compression) {
    case Compression::kNone: return "";
    case Compression::kZstd: return "zstd";
    case Compression::kLz4: return "lz4";
  }
  return "";
}

Compression parse_compression_option(const std::string& text) {
  if (text == "none") return Compression::kNone;
  if (text == "zstd") return Compression::kZstd;
  if (text == "lz4") return Compression::kLz4;
  throw std::invalid_argument("compression '" + text + "' must be zstd, lz4 or none");
}

void compress(Compression compression, const uint8_t* data, std::size_t size, std::vector<uint8_t>& out) {
  const std::size_t at = out.size();
  switch (compression) {
    case Compression::kNone:
      out.insert(out.end(), data, data + size);
      return;
    case Compression::kZstd: {
      out.resize(at + ZSTD_compressBound(size));
      const std::size_t n = ZSTD_compress(out.data() + at, out.size() - at, data, size, 3);
      if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
      out.resize(at + n);
      return;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = size;  // lets readers size their buffer
      out.resize(at + LZ4F_compressFrameBound(size, &prefs));
      const std::size_t n = LZ4F_compressFrame(out.data() + at, out.size() - at, data, size, &prefs);
      if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
      out.resize(at + n);
      return;
    }
  }
}

std::vector<uint8_t> decompress(const std::string& name, const uint8_t* data, std::size_t size,
                                uint64_t uncompressed_size) {
  if (name.empty()) {
    if (size != uncompressed_size) {
      throw std::runtime_error("uncompressed chunk holds " + std::to_string(size) +
                               " bytes of records but uncompressed_size says " +
                               std::to_string(uncompressed_size));
    }
    return std::vector<uint8_t>(data, data + size);
  }
  if (name != "zstd" && name != "lz4") {
    throw std::runtime_error("unsupported compression '" + name + "' (this reader knows \"\", zstd, lz4)");
  }
  if (uncompressed_size > max_chunk_bytes) {
    throw std::runtime_error("uncompressed_size " + std::to_string(uncompressed_size) +
                             " is beyond this reader's limit of " + std::to_string(max_chunk_bytes) +
                             " bytes per chunk");
  }
  if (name == "zstd") {
    // A frame that states its size must agree before anything is allocated.
    const unsigned long long stated = ZSTD_getFrameContentSize(data, size);
    if (stated != ZSTD_CONTENTSIZE_UNKNOWN && stated != ZSTD_CONTENTSIZE_ERROR && stated != uncompressed_size) {
      throw std::runtime_error("the zstd frame holds " + std::to_string(stated) + " bytes, uncompressed_size says " +
                               std::to_string(uncompressed_size));
    }
  }
  std::vector<uint8_t> out(static_cast<std::size_t>(uncompressed_size));
  std::string error;
  bool finished = false;
  const std::size_t produced = name == "zstd" ? zstd_decode(data, size, out, error, finished)
                                              : lz4_decode(data, size, out, error, finished);
  if (!error.empty()) throw std::runtime_error(name + " data is corrupt: " + error);
  if (!finished || produced != uncompressed_size) {
    throw std::runtime_error(name + " data decodes to " + std::to_string(produced) + " bytes" +
                             (finished ? "" : " and is cut short") + ", uncompressed_size says " +
                             std::to_string(uncompressed_size));
  }
  return out;
}

std::vector<uint8_t> decompress_prefix(const std::string& name, const uint8_t* data, std::size_t size,
                                       uint64_t uncompressed_size) {
  if (name.empty()) {
    return std::vector<uint8_t>(data, data + std::min<uint64_t>(size, uncompressed_size));
  }
  if (name != "zstd" && name != "lz4") {
    throw std::runtime_error("unsupported compression '" + name + "'");
  }
  std::vector<uint8_t> out(static_cast<std::size_t>(std::min<uint64_t>(uncompressed_size, max_chunk_bytes)));
  std::string error;
  bool finished = false;
  const std::size_t produced = name == "zstd" ? zstd_decode(data, size, out, error, finished)
                                              : lz4_decode(data, size, out, error, finished);
  out.resize(produced);
  return out;
}

}  // namespace flisp::recording::mcap
