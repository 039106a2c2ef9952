// The type registry: names, hashes, IDL text, and the type supports made from it.
#include <catch2/catch.hpp>

#include <fastdds/dds/topic/TopicDataType.hpp>

#include <memory>

#include "core/introspection/idl_parser.h"
#include "core/type_info.h"
#include "flisp/msg/path.h"
#include "flisp/msg/point_cloud.h"

using flisp::core::type_info;

TEST_CASE("every registered type has a scoped name, a hash and parseable IDL") {
  for (const auto& info : flisp::core::registered_types()) {
    INFO(info.idl_name);
    CHECK(info.idl_name.rfind("flisp::msg::", 0) == 0);
    CHECK(info.type_hash.size() == 16);
    CHECK(info.dds_type_name == info.idl_name + "#" + info.type_hash);
    const auto types = flisp::introspection::parse_idl(info.idl_text, info.idl_name);
    CHECK(types.contains(info.idl_name));
    CHECK(&flisp::core::type_info_by_name(info.dds_type_name) == &info);
  }
}

TEST_CASE("unknown names are refused with the known ones listed") {
  CHECK_THROWS_WITH(flisp::core::type_info_by_name("flisp::msg::Nope"),
                    Catch::Contains("flisp::msg::PointCloud"));
}

TEST_CASE("type supports carry the hashed name and whether the type is bounded") {
  // PointCloud is bounded everywhere (Fast DDS data sharing applies); Path has
  // an unbounded sequence of poses.
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> cloud(
      type_info<flisp::msg::PointCloud>().make_type_support());
  CHECK(cloud->getName() == type_info<flisp::msg::PointCloud>().dds_type_name);
  CHECK(cloud->is_bounded());
  std::unique_ptr<eprosima::fastdds::dds::TopicDataType> path(
      type_info<flisp::msg::Path>().make_type_support());
  CHECK_FALSE(path->is_bounded());
}

TEST_CASE("boundedness follows every member, base and recursion") {
  const auto types = flisp::introspection::parse_idl(R"(
    module m {
      struct Leaf { string<8> name; double v[3]; };
      struct Open { string name; };
      struct Holder { sequence<Leaf, 4> leaves; };
      struct Derived : Open { long x; };
      struct Tree;
      struct Tree { sequence<Tree, 2> children; };
    };)");
  CHECK(flisp::introspection::is_bounded(types.get_struct("m::Leaf")));
  CHECK_FALSE(flisp::introspection::is_bounded(types.get_struct("m::Open")));
  CHECK(flisp::introspection::is_bounded(types.get_struct("m::Holder")));
  CHECK_FALSE(flisp::introspection::is_bounded(types.get_struct("m::Derived")));
  CHECK_FALSE(flisp::introspection::is_bounded(types.get_struct("m::Tree")));
}
