#include "components/recording/mcap_crc.h"

#include <zlib.h>

#include <algorithm>

namespace flisp::recording::mcap {

uint32_t crc32_update(uint32_t crc, const uint8_t* data, std::size_t size) {
  // zlib's crc32 takes uInt lengths: feed large buffers in pieces.
  while (size > 0) {
    const auto piece = static_cast<uInt>(std::min<std::size_t>(size, std::size_t{1} << 30));
    crc = static_cast<uint32_t>(crc32(crc, data, piece));
    data += piece;
    size -= piece;
  }
  return crc;
}

}  // namespace flisp::recording::mcap
