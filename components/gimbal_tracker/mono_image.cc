#include "components/gimbal_tracker/mono_image.h"

namespace flisp::tracker {

std::string check_mono8(const std::string& encoding, uint32_t width, uint32_t height, uint32_t step,
                        std::size_t size) {
  if (encoding != "mono8") return "encoding '" + encoding + "' is not mono8";
  if (width == 0 || height == 0) {
    return "empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")";
  }
  if (step < width) {
    return "step " + std::to_string(step) + " is below the width " + std::to_string(width);
  }
  const std::size_t needed = static_cast<std::size_t>(step) * height;
  if (size < needed) {
    return "data has " + std::to_string(size) + " bytes, step x height needs " +
           std::to_string(needed);
  }
  return "";
}

}  // namespace flisp::tracker
