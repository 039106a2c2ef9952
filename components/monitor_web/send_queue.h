// A connection's outgoing bytes, bounded: messages queue whole, and the event
// loop writes from the front as the socket accepts. Data messages (the
// Foxglove messageData frames) may be dropped, oldest first, to make room;
// control messages (HTTP responses, JSON, close frames) are never dropped: a
// client so slow that those no longer fit has to be disconnected.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace flisp::monitor_web {

class SendQueue {
 public:
  explicit SendQueue(std::size_t capacity_bytes) : capacity_(capacity_bytes) {}

  /// Queues a message that must arrive. False (nothing queued) when it does
  /// not fit even after dropping every unstarted data message: the client is
  /// too slow.
  bool push_control(std::string bytes);
  /// Queues a data message, dropping the oldest unstarted data messages while
  /// it does not fit; a message larger than the capacity is dropped itself.
  /// Returns the number of messages dropped (counted in dropped()).
  std::size_t push_data(std::string bytes);

  bool empty() const { return messages_.empty(); }
  std::size_t bytes() const { return bytes_; }
  /// The unwritten bytes of the front message.
  const char* front_data() const { return messages_.front().bytes.data() + written_; }
  std::size_t front_size() const { return messages_.front().bytes.size() - written_; }
  /// Marks `n` bytes of the front message written (pops it when done).
  void consume(std::size_t n);

  uint64_t dropped() const { return dropped_; }

 private:
  struct Message {
    std::string bytes;
    bool droppable;
  };
  // Drops unstarted data messages, oldest first, until `needed` more bytes fit.
  std::size_t make_room(std::size_t needed);

  std::size_t capacity_;
  std::deque<Message> messages_;
  std::size_t bytes_ = 0;    // queued, including the written part of the front
  std::size_t written_ = 0;  // of the front message
  uint64_t dropped_ = 0;
};

}  // namespace flisp::monitor_web
