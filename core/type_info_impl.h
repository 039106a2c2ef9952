// Used only by the generated type registry: builds a TypeInfo from a
// generated class and its Fast DDS type support.
#pragma once

#include "core/type_info.h"

namespace flisp::core {

template <class Msg, class PubSubType>
TypeInfo make_type_info(const char* idl_name, const char* hash, const char* idl_text) {
  TypeInfo info{idl_name,
                hash,
                std::string(idl_name) + "#" + hash,
                idl_text,
                std::type_index(typeid(Msg)),
                nullptr,
                [] { return static_cast<void*>(new Msg()); },
                [](void* data) { delete static_cast<Msg*>(data); }};
  info.make_type_support = []() -> eprosima::fastdds::dds::TopicDataType* {
    auto* support = new PubSubType();
    support->setName(type_info_by_cpp_type(typeid(Msg)).dds_type_name.c_str());
    return support;
  };
  return info;
}

}  // namespace flisp::core
