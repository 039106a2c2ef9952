// A chunk's records out of its compression: "none", "bz2" (libbz2) or "lz4"
// (ROS's roslz4 writes the LZ4 frame format; liblz4's lz4frame).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "components/rosbag/bag_error.h"

namespace flisp::rosbag {

/// Whether the chunk compression `name` is one this reader decompresses.
bool known_compression(const std::string& name);

/// Decompresses `size` bytes of "bz2" or "lz4" data to exactly
/// `uncompressed_size` bytes ("none" chunks are read as they are). The output
/// grows with what the stream really yields, so a lying size allocates nothing
/// it does not fill. Throws BagError at `where` when the stream is corrupt,
/// ends early, or yields more or fewer bytes than `uncompressed_size`.
std::vector<uint8_t> decompress_chunk(const std::string& compression, const uint8_t* data,
                                      std::size_t size, uint64_t uncompressed_size,
                                      const BagLocation& where);

}  // namespace flisp::rosbag
