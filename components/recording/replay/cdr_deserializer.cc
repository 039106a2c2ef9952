#include "components/recording/replay/cdr_deserializer.h"

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <exception>
#include <stdexcept>
#include <string>

namespace flisp::recording::replay {

struct CdrDeserializer::Impl {
  const core::TypeInfo& type;
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> support;
};

CdrDeserializer::CdrDeserializer(const core::TypeInfo& type)
    : impl_(std::make_unique<Impl>(Impl{type, std::unique_ptr<eprosima::fastdds::dds::TopicDataType>(
                                                  type.make_type_support())})) {}

CdrDeserializer::~CdrDeserializer() = default;

core::ErasedMessage CdrDeserializer::deserialize(const std::vector<uint8_t>& cdr) const {
  const core::TypeInfo& type = impl_->type;
  auto fail = [&](const std::string& why) {
    return std::runtime_error(std::to_string(cdr.size()) + " recorded bytes do not decode as " +
                              type.idl_name + ": " + why);
  };
  if (cdr.size() < 4) throw fail("shorter than the 4-byte CDR encapsulation header");
  // The payload borrows the recorded bytes (no copy of a multi-megabyte cloud)
  // and lets go of them before its destructor would free them.
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  payload.data = const_cast<uint8_t*>(cdr.data());
  payload.length = static_cast<uint32_t>(cdr.size());
  payload.max_size = payload.length;
  struct Release {
    eprosima::fastrtps::rtps::SerializedPayload_t& payload;
    ~Release() { payload.data = nullptr; }
  } release{payload};

  std::shared_ptr<void> message(type.create_data(), type.delete_data);
  bool ok = false;
  try {
    ok = impl_->support->deserialize(&payload, message.get());
  } catch (const std::exception& error) {  // fastcdr throws on bounds the generated code does not catch
    throw fail(error.what());
  }
  if (!ok) throw fail("truncated or malformed CDR");
  return message;
}

}  // namespace flisp::recording::replay
