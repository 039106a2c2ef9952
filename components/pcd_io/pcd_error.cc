#include "components/pcd_io/pcd_error.h"

#include <utility>

namespace flisp::pcd {

std::string PcdLocation::to_string() const {
  if (line > 0) return file + ":" + std::to_string(line);
  if (byte >= 0) return file + ": byte " + std::to_string(byte);
  return file;
}

PcdError::PcdError(PcdLocation where, const std::string& message)
    : std::runtime_error(where.to_string() + ": " + message),
      where_(std::move(where)),
      message_(message) {}

}  // namespace flisp::pcd
