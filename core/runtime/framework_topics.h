// Topics the framework itself uses, on every deployment.
#pragma once

namespace flisp::core::runtime {

inline constexpr const char* kHealthTopic = "flisp/health";     ///< msg::ComponentHealth, 1 Hz
inline constexpr const char* kLogTopic = "flisp/log";           ///< msg::LogRecord
inline constexpr const char* kClockAckTopic = "flisp/clock_ack";///< msg::ClockAck (lock-step)

}  // namespace flisp::core::runtime
