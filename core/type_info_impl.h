// Used only by the generated type registry: builds a TypeInfo from a
// generated class and its Fast DDS type support.
#pragma once

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <string>

#include "core/type_info.h"

namespace flisp::core {

/// Whether the struct `idl_name` of `idl_text` has only bounded members
/// (parsed with core/introspection; defined in type_info.cc).
bool idl_struct_is_bounded(const char* idl_text, const std::string& idl_name);

/// The generated type support with our DDS name and a correct is_bounded():
/// fastddsgen 2.3 reports every struct with an enum member as unbounded, which
/// would keep Fast DDS data sharing off for PointCloud (docs/transport.md).
template <class PubSubType>
class RegisteredTypeSupport : public PubSubType {
 public:
  RegisteredTypeSupport(const std::string& dds_type_name, bool bounded) : bounded_(bounded) {
    this->setName(dds_type_name.c_str());
  }
#ifdef TOPIC_DATA_TYPE_API_HAS_IS_BOUNDED
  bool is_bounded() const override { return bounded_; }
#endif

 private:
  bool bounded_;
};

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
    const TypeInfo& self = type_info_by_cpp_type(typeid(Msg));
    static const bool bounded = idl_struct_is_bounded(self.idl_text, self.idl_name);
    return new RegisteredTypeSupport<PubSubType>(self.dds_type_name, bounded);
  };
  return info;
}

}  // namespace flisp::core
