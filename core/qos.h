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
};

std::string to_string(Reliability value);
std::string to_string(Durability value);
std::string to_string(WhenBusy value);
/// "reliability=reliable durability=volatile depth=1 when_busy=keep_latest"
std::string to_string(const QoS& qos);

}  // namespace flisp::core
