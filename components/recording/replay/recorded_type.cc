#include "components/recording/replay/recorded_type.h"

#include <stdexcept>

namespace flisp::recording::replay {

const core::TypeInfo& build_type_for(const RecordedTopic& topic) {
  const core::DdsTypeName recorded = core::split_dds_type_name(topic.dds_type_name);
  const core::TypeInfo* type = nullptr;
  try {
    type = &core::type_info_by_name(recorded.idl_name);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("recorded topic '" + topic.topic + "' has type '" +
                                topic.dds_type_name + "', which this build does not know (" +
                                error.what() + ")");
  }
  if (recorded.type_hash.empty()) {
    throw std::invalid_argument("recorded topic '" + topic.topic + "' has type '" + topic.dds_type_name +
                                "' without an IDL hash: it cannot be checked against this build's " +
                                type->dds_type_name);
  }
  if (recorded.type_hash != type->type_hash) {
    throw std::invalid_argument("recorded topic '" + topic.topic + "' has " + recorded.idl_name +
                                " with IDL hash " + recorded.type_hash + ", this build's is " +
                                type->type_hash +
                                ": the IDL changed since the recording, its bytes would be misread");
  }
  return *type;
}

}  // namespace flisp::recording::replay
