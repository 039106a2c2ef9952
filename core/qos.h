// Quality of service of a port, in the framework's own terms (no DDS types).
#pragma once

#include <cstdint>
#include <string>

namespace flisp::core {

enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };

/// What an input does with messages that arrive while its handler is busy.
enum class WhenBusy {
  kKeepLatest,  ///< keep only the newest unhandled message (count the others as dropped)
  kQueue,       ///< queue up to `depth` messages, dropping (and counting) the oldest
};

struct QoS {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  uint32_t depth = 1;                      ///< DDS history depth and input queue length
  WhenBusy when_busy = WhenBusy::kKeepLatest;  ///< inputs only
  /// Inputs only. When the component is idle (nothing queued or running), the
  /// handler runs at once on the delivering thread (the publisher's in this
  /// process, Fast DDS's listener thread for another process's samples)
  /// instead of waking the component's own thread: one thread wake-up less
  /// (docs/transport.md). Handlers still run one at a time and in order; the
  /// price is that the publisher (or the listener) waits for the handler.
  bool run_inline = false;
};

std::string to_string(Reliability value);
std::string to_string(Durability value);
std::string to_string(WhenBusy value);
/// "reliability=reliable durability=volatile depth=1 when_busy=keep_latest",
/// followed by " run_inline" when set
std::string to_string(const QoS& qos);

}  // namespace flisp::core
