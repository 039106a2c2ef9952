// A Fast DDS type support that carries serialized bytes unchanged, so tools can
// read and write any topic by its type name without its generated code.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include "core/runtime/dds_domain.h"

namespace flisp::core::runtime {

class SerializedTopicDataType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit SerializedTopicDataType(const std::string& dds_type_name);

  /// `data` is a SerializedSample; its bytes start with the encapsulation header.
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool force_md5) override;
  void* createData() override;
  void deleteData(void* data) override;
};

}  // namespace flisp::core::runtime
