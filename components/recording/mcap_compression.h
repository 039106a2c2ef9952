// Chunk compression as MCAP names it: "" (none), "zstd" (a zstd frame) and
// "lz4" (the LZ4 *frame* format of lz4frame.h, not raw LZ4 blocks).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flisp::recording::mcap {

enum class Compression { kNone, kZstd, kLz4 };

/// The name in Chunk records: "", "zstd", "lz4".
std::string compression_name(Compression compression);
/// "none", "zstd", "lz4" (the command-line spelling); throws std::invalid_argument otherwise.
Compression parse_compression_option(const std::string& text);

/// Appends the compressed form of `data` to `out`.
void compress(Compression compression, const uint8_t* data, std::size_t size, std::vector<uint8_t>& out);

/// The largest uncompressed chunk decompress() accepts (default 4 GiB): chunks
/// are held whole in memory, and a corrupt uncompressed_size must not allocate
/// more. The fuzz target lowers it.
void set_max_uncompressed_chunk_bytes(uint64_t bytes);

/// Decompresses a chunk's records compressed as `name` (a Chunk's compression
/// field) into exactly `uncompressed_size` bytes. Throws std::runtime_error
/// naming the problem (unknown compression, corrupt data, size mismatch).
std::vector<uint8_t> decompress(const std::string& name, const uint8_t* data, std::size_t size,
                                uint64_t uncompressed_size);

/// As much of the start of a truncated compressed stream as decodes (at most
/// `uncompressed_size` bytes), for counting what a cut-off chunk held; never throws
/// on corrupt or short input, only on an unknown compression name.
std::vector<uint8_t> decompress_prefix(const std::string& name, const uint8_t* data, std::size_t size,
                                       uint64_t uncompressed_size);

}  // namespace flisp::recording::mcap
