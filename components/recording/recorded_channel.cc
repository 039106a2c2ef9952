#include "components/recording/recorded_channel.h"

namespace flisp::recording {

uint16_t add_recorded_channel(mcap::McapWriter& writer, const RecordedTopic& topic,
                              std::map<std::string, std::string> metadata) {
  const std::string idl_name = topic.dds_type_name.substr(0, topic.dds_type_name.find('#'));
  const uint16_t schema = topic.idl_text.empty() ? 0 : writer.add_schema(idl_name, "omgidl", topic.idl_text);
  metadata["dds_type_name"] = topic.dds_type_name;
  return writer.add_channel(schema, topic.topic, "cdr", metadata);
}

}  // namespace flisp::recording
