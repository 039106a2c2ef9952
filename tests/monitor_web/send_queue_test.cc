// The per-connection send queue (components/monitor_web/send_queue.h): data
// messages dropped oldest first, control messages never, the message being
// written kept whole.
#include <catch2/catch.hpp>

#include "components/monitor_web/send_queue.h"

using flisp::monitor_web::SendQueue;

namespace {
std::string drain(SendQueue& q) {
  std::string out;
  while (!q.empty()) {
    out.append(q.front_data(), q.front_size());
    q.consume(q.front_size());
  }
  return out;
}
}  // namespace

TEST_CASE("data messages past the capacity drop the oldest data, never control") {
  SendQueue q(10);
  CHECK(q.push_control("C1"));
  CHECK(q.push_data("d1") == 0);
  CHECK(q.push_data("d2") == 0);
  CHECK(q.push_data("d3") == 0);
  CHECK(q.bytes() == 8);
  CHECK(q.push_data("d4xx") == 1);  // d1 goes
  CHECK(q.dropped() == 1);
  CHECK(drain(q) == "C1d2d3d4xx");
  CHECK(q.bytes() == 0);
}

TEST_CASE("a control message that cannot fit refuses; one that can makes room from data") {
  SendQueue q(6);
  CHECK(q.push_data("ddd") == 0);
  CHECK(q.push_control("CCCC"));  // drops the data message
  CHECK(q.dropped() == 1);
  CHECK_FALSE(q.push_control("CCC"));  // 4 + 3 > 6, nothing droppable
  CHECK(drain(q) == "CCCC");
}

TEST_CASE("the partly written front message is never dropped, an oversized one is") {
  SendQueue q(8);
  CHECK(q.push_data("abcd") == 0);
  q.consume(2);
  CHECK(std::string(q.front_data(), q.front_size()) == "cd");
  CHECK(q.push_data("efghij") == 1);  // cannot drop "abcd" half written: the new one goes
  CHECK(q.push_data("123456789") == 1);  // larger than the queue
  CHECK(q.dropped() == 2);
  CHECK(q.push_data("ef") == 0);
  CHECK(drain(q) == "cdef");
}
