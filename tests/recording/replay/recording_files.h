// Test recordings: messages of this build's types as CDR, and MCAP files
// written through the recorder (components/recording/recorder.h).
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <memory>
#include <string>
#include <vector>

#include "components/recording/message_source.h"
#include "components/recording/recorder.h"
#include "core/type_info.h"

namespace flisp::recording::replay::test {

/// `message` serialized by its generated type support, encapsulation header first.
template <class T>
std::vector<uint8_t> to_cdr(const T& message) {
  const core::TypeInfo& type = core::type_info<T>();
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> support(type.make_type_support());
  T copy = message;  // the type support's interface is not const
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support->getSerializedSizeProvider(&copy)());
  if (!support->serialize(&copy, &payload)) throw std::runtime_error("cannot serialize a test message");
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

/// A recorded topic of this build's type T.
template <class T>
RecordedTopic topic_of(const std::string& name) {
  const core::TypeInfo& type = core::type_info<T>();
  return {name, type.dds_type_name, type.idl_text};
}

/// Writes `messages` (topic_index into `topics`) to an MCAP file at `path`.
inline void write_recording(const std::string& path, const std::vector<RecordedTopic>& topics,
                            const std::vector<RecordedMessage>& messages) {
  RecorderOptions options;
  options.output_path = path;
  Recorder recorder(options);
  std::vector<std::size_t> index;
  for (const RecordedTopic& topic : topics) index.push_back(recorder.add_topic(topic, {}));
  for (const RecordedMessage& message : messages) {
    std::vector<uint8_t> data = message.data;
    recorder.push(index.at(message.topic_index), message.log_time_ns, message.publish_time_ns,
                  std::move(data));
  }
  recorder.close();
}

}  // namespace flisp::recording::replay::test
