// Message types known to the framework: name, hash and IDL text of each.
#pragma once

#include <string>
#include <typeindex>
#include <vector>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace flisp::core {

/// Everything the runtime needs to carry one IDL struct, without the caller
/// including any Fast DDS header.
struct TypeInfo {
  std::string idl_name;       ///< scoped IDL name, e.g. "flisp::msg::PointCloud"
  std::string type_hash;      ///< 16 hex digits over the IDL the type was built from
  std::string dds_type_name;  ///< name on the wire: idl_name + "#" + type_hash
  const char* idl_text;       ///< self-contained IDL defining the type (omgidl)
  std::type_index cpp_type;   ///< the generated C++ class
  /// New type support (a Fast DDS TopicDataType named dds_type_name); the caller owns it.
  eprosima::fastdds::dds::TopicDataType* (*make_type_support)();
  void* (*create_data)();           ///< new default-constructed message
  void (*delete_data)(void*);       ///< deletes what create_data made
};

/// Every type of the generated registry (idl/), built at compile time.
const std::vector<TypeInfo>& registered_types();

/// The type whose DDS or IDL name is `name`; throws std::invalid_argument naming
/// the known types when there is none.
const TypeInfo& type_info_by_name(const std::string& name);

/// The entry for a C++ message type; throws std::invalid_argument when the
/// class is not generated from idl/.
const TypeInfo& type_info_by_cpp_type(std::type_index type);

template <class T>
const TypeInfo& type_info() {
  static const TypeInfo& info = type_info_by_cpp_type(typeid(T));
  return info;
}

/// Splits "flisp::msg::PointCloud#0123456789abcdef" into name and hash
/// (hash empty when the name carries none, as with other vendors' types).
struct DdsTypeName {
  std::string idl_name;
  std::string type_hash;
};
DdsTypeName split_dds_type_name(const std::string& dds_type_name);

}  // namespace flisp::core
