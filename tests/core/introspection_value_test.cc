// Value: path lookup, accessors, and the YAML and JSON renderings.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/introspection/value.h"
#include "core/introspection/value_render.h"

namespace fi = flisp::introspection;
using fi::Value;

namespace {

Value point(double x, double y) {
  return Value::from_struct({{"x", Value::from_double(x)}, {"y", Value::from_double(y)}});
}

/// A message with one of everything.
Value sample() {
  return Value::from_struct({
      {"header", Value::from_struct({{"stamp", Value::from_struct({{"sec", Value::from_int(-3)},
                                                                   {"nanosec", Value::from_uint(500)}})},
                                     {"frame_id", Value::from_string("os_lidar")}})},
      {"ok", Value::from_bool(true)},
      {"state", Value::from_enum("PATH_BLOCKED", 2)},
      {"ratio", Value::from_float(0.1f)},
      {"big", Value::from_double(1e20)},
      {"whole", Value::from_double(2)},
      {"empty", Value::from_string("")},
      {"note", Value::from_string("a: b # c\n\"q\"")},
      {"poses", Value::from_array({point(1, 2), point(3.5, -4)})},
      {"grid", Value::from_array({Value::from_array({Value::from_int(1), Value::from_int(2)}),
                                  Value::from_array({Value::from_int(3)})})},
      {"none", Value::from_array({})},
      {"data", Value::from_bytes({1, 2, 3})},
  });
}

}  // namespace

TEST_CASE("find walks field names and indices", "[introspection][value]") {
  const Value value = sample();
  CHECK(value.find("header.stamp.sec")->as_int() == -3);
  CHECK(value.find("header.frame_id")->as_string() == "os_lidar");
  CHECK(value.find("poses[1].x")->as_double() == 3.5);
  CHECK(value.find("grid[0][1]")->as_int() == 2);
  CHECK(value.find("") == &value);
  CHECK(value.find("poses")->elements().size() == 2);
  CHECK(value.find("poses")->find("[0].y")->as_double() == 2.0);
  CHECK(value.find("missing") == nullptr);
  CHECK(value.find("header.missing.deeper") == nullptr);
  CHECK(value.find("poses[2].x") == nullptr);
  CHECK(value.find("poses[99999999999999999999999]") == nullptr);
  CHECK(value.find("ok.x") == nullptr);
  CHECK(value.find("header[0]") == nullptr);
  CHECK(value.find("data[0]") == nullptr);  // byte buffers are leaves
  CHECK(value.field("ok")->as_bool());
  CHECK(value.field("nope") == nullptr);
}

TEST_CASE("malformed paths throw, even below a missing field", "[introspection][value]") {
  const Value value = sample();
  CHECK_THROWS_WITH(value.find("a..b"), "malformed field path 'a..b': expected a field name at character 3");
  CHECK_THROWS_WITH(value.find("poses[x]"),
                    "malformed field path 'poses[x]': expected an index at character 7");
  CHECK_THROWS_WITH(value.find("poses[1"), "malformed field path 'poses[1': expected ']' at character 8");
  CHECK_THROWS_WITH(value.find("missing.x y"),
                    "malformed field path 'missing.x y': expected '.' or '[' at character 10");
  CHECK_THROWS_WITH(value.find(".x"), "malformed field path '.x': expected a field name at character 1");
  CHECK_THROWS_WITH(value.find("x."), "malformed field path 'x.': expected a field name at character 3");
}

TEST_CASE("numbers convert with as_double, other kinds throw", "[introspection][value]") {
  const Value value = sample();
  CHECK(value.find("header.stamp.sec")->as_double() == -3.0);
  CHECK(value.find("header.stamp.nanosec")->as_double() == 500.0);
  CHECK(value.find("ok")->as_double() == 1.0);
  CHECK(value.find("state")->as_double() == 2.0);
  CHECK(value.find("ratio")->as_double() == static_cast<double>(0.1f));
  CHECK(value.find("state")->is_number());
  CHECK_FALSE(value.find("header.frame_id")->is_number());
  CHECK_THROWS_WITH(value.find("header.frame_id")->as_double(), "value is a string, not a number");
  CHECK_THROWS_WITH(value.find("poses")->as_string(), "value is an array, not a string");
  CHECK_THROWS_WITH(Value::from_int(-1).as_uint(), "value -1 is negative, not a uint");
  CHECK_THROWS_WITH(Value::from_bool(true).as_int(), "value is a bool, not an int");
  CHECK_THROWS_WITH(Value::from_uint(std::numeric_limits<std::uint64_t>::max()).as_int(),
                    "value 18446744073709551615 does not fit in an int64");
  CHECK(Value::from_uint(7).as_int() == 7);
  CHECK(Value::from_int(7).as_uint() == 7);
}

TEST_CASE("to_yaml prints like ros2 topic echo", "[introspection][value]") {
  CHECK(fi::to_yaml(sample()) ==
        "header:\n"
        "  stamp:\n"
        "    sec: -3\n"
        "    nanosec: 500\n"
        "  frame_id: os_lidar\n"
        "ok: true\n"
        "state: PATH_BLOCKED  # 2\n"
        "ratio: 0.1\n"
        "big: 1.0e+20\n"
        "whole: 2.0\n"
        "empty: ''\n"
        "note: \"a: b # c\\n\\\"q\\\"\"\n"
        "poses:\n"
        "- x: 1.0\n"
        "  y: 2.0\n"
        "- x: 3.5\n"
        "  y: -4.0\n"
        "grid:\n"
        "- - 1\n"
        "  - 2\n"
        "- - 3\n"
        "none: []\n"
        "data: <3 bytes>\n");
}

TEST_CASE("to_yaml truncates arrays and can show bytes", "[introspection][value]") {
  std::vector<Value> many;
  for (int i = 0; i < 20; ++i) many.push_back(Value::from_int(i));
  const Value value =
      Value::from_struct({{"many", Value::from_array(many)}, {"data", Value::from_bytes({9, 8, 7})}});
  CHECK(fi::to_yaml(value, fi::RenderOptions{2, false}) ==
        "many:\n"
        "- 0\n"
        "- 1\n"
        "- \"... (18 more)\"\n"
        "data:\n"
        "- 9\n"
        "- 8\n"
        "- \"... (1 more)\"\n");
  const std::string all = fi::to_yaml(value, fi::RenderOptions{0, true});
  CHECK_THAT(all, Catch::Contains("- 19\n"));
  CHECK_THAT(fi::to_yaml(value), Catch::Contains("- 15\n- \"... (4 more)\"\n"));
}

TEST_CASE("to_yaml quotes strings that would read back differently", "[introspection][value]") {
  const auto yaml = [](const std::string& text) { return fi::to_yaml(Value::from_string(text)); };
  CHECK(yaml("base_link") == "base_link\n");
  CHECK(yaml("/ugv/cloud") == "/ugv/cloud\n");
  CHECK(yaml("two words") == "two words\n");
  CHECK(yaml("true") == "\"true\"\n");
  CHECK(yaml("No") == "\"No\"\n");
  CHECK(yaml("null") == "\"null\"\n");
  CHECK(yaml("12") == "\"12\"\n");
  CHECK(yaml("-1") == "\"-1\"\n");
  CHECK(yaml(".nan") == "\".nan\"\n");
  CHECK(yaml("trailing ") == "\"trailing \"\n");
  CHECK(yaml("caf\xc3\xa9") == "\"caf\xc3\xa9\"\n");
  CHECK(yaml(std::string("a\0b\x7f\xff", 5)) == "\"a\\x00b\\x7f\\xff\"\n");
  CHECK(yaml("tab\there") == "\"tab\\there\"\n");
}

TEST_CASE("special floats", "[introspection][value]") {
  const Value value = Value::from_array(
      {Value::from_double(std::nan("")), Value::from_double(std::numeric_limits<double>::infinity()),
       Value::from_double(-std::numeric_limits<double>::infinity()), Value::from_double(1.5e-7),
       Value::from_float(3.4e38f), Value::from_double(-0.0)});
  CHECK(fi::to_yaml(value) == "- .nan\n- .inf\n- -.inf\n- 1.5e-07\n- 3.4e+38\n- -0.0\n");
  CHECK(fi::to_json(value) == "[\"NaN\",\"Infinity\",\"-Infinity\",1.5e-07,3.4e+38,-0.0]");
}

TEST_CASE("to_json is compact and valid", "[introspection][value]") {
  CHECK(fi::to_json(sample()) ==
        "{\"header\":{\"stamp\":{\"sec\":-3,\"nanosec\":500},\"frame_id\":\"os_lidar\"},\"ok\":true,"
        "\"state\":\"PATH_BLOCKED\",\"ratio\":0.1,\"big\":1.0e+20,\"whole\":2.0,\"empty\":\"\","
        "\"note\":\"a: b # c\\n\\\"q\\\"\",\"poses\":[{\"x\":1.0,\"y\":2.0},{\"x\":3.5,\"y\":-4.0}],"
        "\"grid\":[[1,2],[3]],\"none\":[],\"data\":\"<3 bytes>\"}");
  CHECK(fi::to_json(Value::from_bytes({1, 2, 3}), fi::RenderOptions{2, false}) == "[1,2,\"... (1 more)\"]");
  CHECK(fi::to_json(Value::from_array({Value::from_int(1)}), fi::RenderOptions{0, true}) == "[1]");
  CHECK(fi::to_json(Value::from_string(std::string("\x01\xff\xc3\xa9\\", 5))) ==
        "\"\\u0001\\u00ff\xc3\xa9\\\\\"");
  CHECK(fi::to_json(Value::from_struct({})) == "{}");
  CHECK(fi::to_yaml(Value::from_struct({})) == "{}\n");
}
