// MessagePool: a DDS reader's messages come back for reuse when the last
// holder lets go, within a bound, and outlive the pool's reader.
#include <catch2/catch.hpp>

#include <vector>

#include "core/runtime/message_pool.h"

using flisp::core::runtime::MessagePool;

namespace {
int created = 0;
int destroyed = 0;
void* make_vector() {
  ++created;
  return new std::vector<int>();
}
void free_vector(void* data) {
  ++destroyed;
  delete static_cast<std::vector<int>*>(data);
}
}  // namespace

TEST_CASE("a shared message returns to the pool when its last holder lets go") {
  created = destroyed = 0;
  auto pool = MessagePool::make(make_vector, free_vector, 2);
  void* data = pool->acquire();
  CHECK(created == 1);
  static_cast<std::vector<int>*>(data)->assign(1000, 7);
  auto first = pool->share(data);
  auto second = first;
  first.reset();
  CHECK(pool->idle() == 0);  // still held
  second.reset();
  CHECK(pool->idle() == 1);
  // The next acquire reuses it, with its capacity (no new allocation).
  void* again = pool->acquire();
  CHECK(again == data);
  CHECK(created == 1);
  CHECK(static_cast<std::vector<int>*>(again)->capacity() >= 1000);
  pool->release(again);
  pool.reset();
  CHECK(destroyed == 1);
}

TEST_CASE("the pool keeps at most its capacity of idle messages") {
  created = destroyed = 0;
  auto pool = MessagePool::make(make_vector, free_vector, 2);
  std::vector<void*> taken;
  for (int i = 0; i < 5; ++i) taken.push_back(pool->acquire());
  CHECK(created == 5);
  for (void* data : taken) pool->release(data);
  CHECK(pool->idle() == 2);
  CHECK(destroyed == 3);
  pool.reset();
  CHECK(destroyed == 5);
}

TEST_CASE("a message outlives the pool's owner and is freed with the last holder") {
  created = destroyed = 0;
  auto pool = MessagePool::make(make_vector, free_vector, 2);
  auto message = pool->share(pool->acquire());
  pool.reset();  // the reader is gone; the message keeps the pool alive
  CHECK(destroyed == 0);
  message.reset();
  CHECK(destroyed == 1);
}
