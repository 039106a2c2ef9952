#include "core/runtime/message_pool.h"

namespace flisp::core::runtime {

std::shared_ptr<MessagePool> MessagePool::make(Create create, Destroy destroy,
                                               std::size_t capacity) {
  return std::shared_ptr<MessagePool>(new MessagePool(create, destroy, capacity));
}

MessagePool::MessagePool(Create create, Destroy destroy, std::size_t capacity)
    : create_(create), destroy_(destroy), capacity_(capacity) {}

MessagePool::~MessagePool() {
  for (void* data : idle_) destroy_(data);
}

void* MessagePool::acquire() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!idle_.empty()) {
      void* data = idle_.back();
      idle_.pop_back();
      return data;
    }
  }
  return create_();
}

void MessagePool::release(void* data) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (idle_.size() < capacity_) {
      idle_.push_back(data);
      return;
    }
  }
  destroy_(data);
}

ErasedMessage MessagePool::share(void* data) {
  // The deleter keeps the pool alive until the last message shared from it is gone.
  return ErasedMessage(data, [pool = shared_from_this()](const void* message) {
    pool->release(const_cast<void*>(message));
  });
}

std::size_t MessagePool::idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return idle_.size();
}

}  // namespace flisp::core::runtime
