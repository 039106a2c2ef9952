#include "core/qos.h"

namespace flisp::core {

std::string to_string(Reliability value) {
  switch (value) {
    case Reliability::kReliable:
      return "reliable";
    case Reliability::kBestEffort:
      return "best_effort";
  }
  return "?";
}

std::string to_string(Durability value) {
  switch (value) {
    case Durability::kVolatile:
      return "volatile";
    case Durability::kTransientLocal:
      return "transient_local";
  }
  return "?";
}

std::string to_string(WhenBusy value) {
  switch (value) {
    case WhenBusy::kKeepLatest:
      return "keep_latest";
    case WhenBusy::kQueue:
      return "queue";
  }
  return "?";
}

std::string to_string(const QoS& qos) {
  return "reliability=" + to_string(qos.reliability) + " durability=" + to_string(qos.durability) +
         " depth=" + std::to_string(qos.depth) + " when_busy=" + to_string(qos.when_busy) +
         (qos.run_inline ? " run_inline" : "");
}

}  // namespace flisp::core
