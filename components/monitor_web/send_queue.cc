#include "components/monitor_web/send_queue.h"

namespace flisp::monitor_web {

std::size_t SendQueue::make_room(std::size_t needed) {
  std::size_t dropped = 0;
  // The front message may be partly written: it stays, or the stream would break.
  for (auto it = messages_.begin() + (written_ > 0 ? 1 : 0);
       bytes_ + needed > capacity_ && it != messages_.end();) {
    if (it->droppable) {
      bytes_ -= it->bytes.size();
      it = messages_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  dropped_ += dropped;
  return dropped;
}

bool SendQueue::push_control(std::string bytes) {
  make_room(bytes.size());
  if (bytes_ + bytes.size() > capacity_) return false;
  bytes_ += bytes.size();
  messages_.push_back({std::move(bytes), false});
  return true;
}

std::size_t SendQueue::push_data(std::string bytes) {
  if (bytes.size() > capacity_) {
    ++dropped_;
    return 1;
  }
  std::size_t dropped = make_room(bytes.size());
  if (bytes_ + bytes.size() > capacity_) {  // control messages fill the queue
    ++dropped_;
    return dropped + 1;
  }
  bytes_ += bytes.size();
  messages_.push_back({std::move(bytes), true});
  return dropped;
}

void SendQueue::consume(std::size_t n) {
  written_ += n;
  if (written_ == messages_.front().bytes.size()) {
    bytes_ -= messages_.front().bytes.size();
    messages_.pop_front();
    written_ = 0;
  }
}

}  // namespace flisp::monitor_web
