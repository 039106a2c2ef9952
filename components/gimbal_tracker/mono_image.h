// A view of an 8-bit grey image owned elsewhere (a flisp::msg::Image's data),
// so the detectors take images without OpenCV or DDS in their headers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace flisp::tracker {

struct MonoImageView {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t step = 0;  ///< bytes per row, >= width
  const uint8_t* data = nullptr;
};

/// "" when `size` bytes hold a width x height mono8 image of row stride `step`
/// with encoding `encoding`; else what is wrong.
std::string check_mono8(const std::string& encoding, uint32_t width, uint32_t height, uint32_t step,
                        std::size_t size);

}  // namespace flisp::tracker
