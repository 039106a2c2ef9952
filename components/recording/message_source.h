// A time-ordered stream of recorded messages as serialized CDR bytes, whatever
// the file they come from (an MCAP recording, an imported ROS 1 bag): what
// `flisp replay`, the replay component and `flisp bag import` read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flisp::recording {

/// One recorded topic.
struct RecordedTopic {
  std::string topic;          ///< topic name as recorded
  std::string dds_type_name;  ///< e.g. "flisp::msg::PointCloud#0123456789abcdef"
  std::string idl_text;       ///< self-contained IDL of the type (omgidl)
};

/// One message: CDR bytes with their 4-byte encapsulation header, as on the wire.
struct RecordedMessage {
  std::size_t topic_index = 0;  ///< index into MessageSource::topics()
  int64_t log_time_ns = 0;      ///< when the recorder received it [ns]
  int64_t publish_time_ns = 0;  ///< the writer's source timestamp [ns]
  std::vector<uint8_t> data;
};

class MessageSource {
 public:
  virtual ~MessageSource() = default;
  virtual const std::vector<RecordedTopic>& topics() const = 0;
  /// The next message in log-time order into `message`; false at the end.
  /// Throws std::runtime_error naming the file and the offset on malformed data.
  virtual bool next(RecordedMessage& message) = 0;
  /// Restarts at the first message whose log time is >= time_ns.
  virtual void seek(int64_t time_ns) = 0;
  /// Log time of the first and of the last message [ns].
  virtual int64_t start_time_ns() const = 0;
  virtual int64_t end_time_ns() const = 0;
};

}  // namespace flisp::recording
