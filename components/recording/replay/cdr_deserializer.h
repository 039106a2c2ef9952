// Recorded CDR bytes back into the generated C++ message, for delivery inside
// a process (the replay component publishes typed messages). Fast DDS stays in
// the .cc.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/component.h"
#include "core/type_info.h"

namespace flisp::recording::replay {

class CdrDeserializer {
 public:
  /// Uses `type`'s generated type support (core/type_info.h); `type` must outlive it.
  explicit CdrDeserializer(const core::TypeInfo& type);
  ~CdrDeserializer();
  CdrDeserializer(const CdrDeserializer&) = delete;
  CdrDeserializer& operator=(const CdrDeserializer&) = delete;

  /// A new message of the type decoded from `cdr` (4-byte encapsulation header
  /// first, as recorded). Throws std::runtime_error naming the type and the
  /// size when the bytes do not decode (truncated, a sequence over its bound).
  core::ErasedMessage deserialize(const std::vector<uint8_t>& cdr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flisp::recording::replay
