// Recycles the messages a DDS reader deserialises into. A 1 MiB point cloud
// taken into a new message costs an allocation and a zero-fill of its data
// before the copy (fastcdr resizes the vector); taken into a message of the
// same size that a handler has let go of, only the copy (docs/transport.md).
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "core/component.h"

namespace flisp::core::runtime {

class MessagePool : public std::enable_shared_from_this<MessagePool> {
 public:
  using Create = void* (*)();
  using Destroy = void (*)(void*);

  /// Keeps at most `capacity` idle messages; more are destroyed when released.
  static std::shared_ptr<MessagePool> make(Create create, Destroy destroy, std::size_t capacity);
  ~MessagePool();
  MessagePool(const MessagePool&) = delete;
  MessagePool& operator=(const MessagePool&) = delete;

  /// An idle message (holding whatever it held last), else a new one.
  void* acquire();
  /// Gives `data` (from acquire()) back without sharing it.
  void release(void* data);
  /// Shares `data` (from acquire()) as an immutable message; it comes back to
  /// the pool when the last holder lets go, even after the reader is gone.
  ErasedMessage share(void* data);

  std::size_t idle() const;

 private:
  MessagePool(Create create, Destroy destroy, std::size_t capacity);

  Create create_;
  Destroy destroy_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<void*> idle_;
};

}  // namespace flisp::core::runtime
