#include "core/runtime/serialized_type.h"

#include <cstring>

namespace flisp::core::runtime {

namespace {
// Initial payload size; payloads grow on demand (PREALLOCATED_WITH_REALLOC).
constexpr uint32_t kInitialPayloadBytes = 64 * 1024;
}  // namespace

SerializedTopicDataType::SerializedTopicDataType(const std::string& dds_type_name) {
  setName(dds_type_name.c_str());
  m_typeSize = kInitialPayloadBytes;
  m_isGetKeyDefined = false;
}

bool SerializedTopicDataType::serialize(void* data,
                                        eprosima::fastrtps::rtps::SerializedPayload_t* payload) {
  const auto& bytes = static_cast<SerializedSample*>(data)->bytes;
  if (bytes.size() < 4) return false;  // no encapsulation header
  if (payload->max_size < bytes.size()) payload->reserve(static_cast<uint32_t>(bytes.size()));
  std::memcpy(payload->data, bytes.data(), bytes.size());
  payload->length = static_cast<uint32_t>(bytes.size());
  payload->encapsulation = bytes[1] == 0 ? CDR_BE : CDR_LE;
  return true;
}

bool SerializedTopicDataType::deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload,
                                          void* data) {
  auto& bytes = static_cast<SerializedSample*>(data)->bytes;
  bytes.assign(payload->data, payload->data + payload->length);
  return true;
}

std::function<uint32_t()> SerializedTopicDataType::getSerializedSizeProvider(void* data) {
  const auto size = static_cast<uint32_t>(static_cast<SerializedSample*>(data)->bytes.size());
  return [size] { return size; };
}

bool SerializedTopicDataType::getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) {
  return false;
}

void* SerializedTopicDataType::createData() { return new SerializedSample(); }

void SerializedTopicDataType::deleteData(void* data) {
  delete static_cast<SerializedSample*>(data);
}

}  // namespace flisp::core::runtime
