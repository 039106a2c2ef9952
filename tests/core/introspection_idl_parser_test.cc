// parse_idl: our message IDL, the IDL features others use, and error messages.
#include <catch2/catch.hpp>

#include <string>

#include "core/introspection/idl_parser.h"
#include "core/type_info.h"

namespace fi = flisp::introspection;

namespace {

/// The member `name` of `def` (own members only); fails the test when absent.
const fi::Member& member(const fi::StructDef& def, const std::string& name) {
  for (const fi::Member& m : def.members) {
    if (m.name == name) return m;
  }
  FAIL("struct " << def.name << " has no member " << name);
  throw std::logic_error("unreachable");
}

std::string member_type(const fi::TypeTable& types, const std::string& struct_name, const std::string& name) {
  return fi::describe(*member(types.get_struct(struct_name), name).type);
}

/// what() of the IdlError that parsing `text` throws.
std::string parse_error(const std::string& text) {
  try {
    fi::parse_idl(text);
  } catch (const fi::IdlError& error) {
    return error.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("every registered message type's IDL parses and defines the type", "[introspection][idl]") {
  REQUIRE_FALSE(flisp::core::registered_types().empty());
  for (const flisp::core::TypeInfo& info : flisp::core::registered_types()) {
    INFO(info.idl_name);
    const fi::TypeTable types = fi::parse_idl(info.idl_text, info.idl_name);
    CHECK(types.find_struct(info.idl_name) != nullptr);
  }
}

TEST_CASE("our PointCloud IDL gives the expected members", "[introspection][idl]") {
  const auto& info = flisp::core::type_info_by_name("flisp::msg::PointCloud");
  const fi::TypeTable types = fi::parse_idl(info.idl_text);
  const fi::StructDef& cloud = types.get_struct("flisp::msg::PointCloud");
  std::vector<std::string> names;
  for (const fi::Member& m : cloud.members) names.push_back(m.name + ": " + fi::describe(*m.type));
  CHECK(names == std::vector<std::string>{"header: flisp::msg::Header", "height: uint32", "width: uint32",
                                          "fields: sequence<flisp::msg::PointField, 32>", "is_bigendian: boolean",
                                          "point_step: uint32", "row_step: uint32", "data: sequence<octet, 16777216>",
                                          "is_dense: boolean"});
  const fi::EnumDef* datatype = types.find_enum("flisp::msg::PointFieldType");
  REQUIRE(datatype != nullptr);
  REQUIRE(datatype->enumerators.size() == 8);
  CHECK(datatype->enumerators[6].name == "POINT_FIELD_FLOAT32");
  CHECK(datatype->enumerators[6].value == 6);
  CHECK(member_type(types, "flisp::msg::Header", "frame_id") == "string<255>");
  // Header: Time (4 + 4) + string (4) + uint32 (4).
  CHECK(types.get_struct("flisp::msg::Header").min_wire_size == 16);
}

TEST_CASE("nested modules, reopened modules and scoped names resolve", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    module a {
      struct T { long x; };
      module b {
        struct T { short y; };
        struct U {
          T inner;        // a::b::T, the nearest enclosing scope
          a::T outer;     // relative through the global scope
          ::a::T global;  // absolute
          b::T same;      // b found from a
        };
      };
    };
    module a { module b { struct V { U u; }; }; };  // reopened
    struct Top { a::b::V v; };
  )");
  CHECK(member_type(types, "a::b::U", "inner") == "a::b::T");
  CHECK(member_type(types, "a::b::U", "outer") == "a::T");
  CHECK(member_type(types, "a::b::U", "global") == "a::T");
  CHECK(member_type(types, "a::b::U", "same") == "a::b::T");
  CHECK(member_type(types, "a::b::V", "u") == "a::b::U");
  CHECK(member_type(types, "Top", "v") == "a::b::V");
  CHECK(types.find_struct("::a::b::V") != nullptr);
  CHECK(types.struct_names() == std::vector<std::string>{"a::T", "a::b::T", "a::b::U", "a::b::V", "Top"});
}

TEST_CASE("typedefs, arrays of arrays, bounded strings and sequences", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    module m {
      typedef double Matrix3[3][3];
      typedef sequence<long, 4> Short4;
      typedef string<8> Name, Other;
      struct S {
        Matrix3 rotation;
        Matrix3 stack[2];
        float grid[2][3];
        Short4 four;
        Name name;
        string<16> label;
        wstring<3> wide;
        sequence<sequence<long>> nested;
        sequence<string<5>, 3> names;
        sequence<Name> more_names;
      };
    };
  )");
  CHECK(member_type(types, "m::S", "rotation") == "double[3][3]");
  CHECK(member_type(types, "m::S", "stack") == "double[2][3][3]");
  CHECK(member_type(types, "m::S", "grid") == "float[2][3]");
  CHECK(member_type(types, "m::S", "four") == "sequence<int32, 4>");
  CHECK(member_type(types, "m::S", "name") == "string<8>");
  CHECK(member_type(types, "m::S", "label") == "string<16>");
  CHECK(member_type(types, "m::S", "wide") == "wstring<3>");
  CHECK(member_type(types, "m::S", "nested") == "sequence<sequence<int32>>");
  CHECK(member_type(types, "m::S", "names") == "sequence<string<5>, 3>");
  CHECK(member_type(types, "m::S", "more_names") == "sequence<string<8>>");
  const fi::TypeSpec& grid = *member(types.get_struct("m::S"), "grid").type;
  REQUIRE(grid.kind == fi::TypeSpec::Kind::kArray);
  CHECK(grid.length == 2);
  CHECK(grid.element->length == 3);
  CHECK(types.find_typedef("m::Other") != nullptr);
  CHECK(types.find_typedef("m::Matrix3") != nullptr);
}

TEST_CASE("every primitive spelling", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    struct P {
      boolean a; char b; wchar c; octet d; int8 e; uint8 f; short g; int16 h;
      unsigned short i; uint16 j; long k; int32 l; unsigned long m; uint32 n;
      long long o; int64 p; unsigned long long q; uint64 r; float s; double t;
    };
  )");
  std::string all;
  for (const fi::Member& m : types.get_struct("P").members) all += fi::describe(*m.type) + " ";
  CHECK(all ==
        "boolean char wchar octet int8 uint8 int16 int16 uint16 uint16 int32 int32 uint32 uint32 "
        "int64 int64 uint64 uint64 float double ");
}

TEST_CASE("enums take implicit and @value ordinals", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    module m {
      enum Color { RED, @value(10) GREEN, BLUE };
      struct S { Color c; m::Color d; };
    };
  )");
  const fi::EnumDef* color = types.find_enum("m::Color");
  REQUIRE(color != nullptr);
  REQUIRE(color->enumerators.size() == 3);
  CHECK(color->enumerators[0].value == 0);
  CHECK(color->enumerators[1].value == 10);
  CHECK(color->enumerators[2].value == 11);
  CHECK(color->find(11)->name == "BLUE");
  CHECK(color->find(1) == nullptr);
  CHECK(member_type(types, "m::S", "d") == "m::Color");
}

TEST_CASE("constants are evaluated and usable as bounds", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    module m {
      const long N = 2 * (3 + 1) - 1;       // 7
      const unsigned long MASK = 0xff & ~0x0f | 1 << 2;
      const short OCT = 010;
      const string GREETING = "hello" " world";
      const double PI = 3.14159;
      const boolean ON = TRUE;
      struct S { double values[N]; sequence<long, N + 1> bounded; string<m::N> label; };
    };
  )");
  CHECK(types.find_const("m::N")->integer == 7);
  CHECK(types.find_const("m::MASK")->integer == 0xf4);
  CHECK(types.find_const("m::OCT")->integer == 8);
  CHECK(types.find_const("m::GREETING")->value_text == "\"hello\" \" world\"");
  CHECK_FALSE(types.find_const("m::GREETING")->integer.has_value());
  CHECK(types.find_const("m::PI")->value_text == "3.14159");
  CHECK(types.find_const("m::ON")->value_text == "TRUE");
  CHECK(member_type(types, "m::S", "values") == "double[7]");
  CHECK(member_type(types, "m::S", "bounded") == "sequence<int32, 8>");
  CHECK(member_type(types, "m::S", "label") == "string<7>");
}

TEST_CASE("inheritance, forward declarations and recursive sequences", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    struct Base { long id; };
    struct Derived : Base { double value; };
    struct Node;
    struct Node { string name; sequence<Node> children; };
  )");
  const fi::StructDef& derived = types.get_struct("Derived");
  REQUIRE(derived.base == types.find_struct("Base"));
  CHECK(derived.members.size() == 1);
  CHECK(derived.min_wire_size == 12);
  CHECK(member_type(types, "Node", "children") == "sequence<Node>");
  CHECK(types.get_struct("Node").min_wire_size == 8);
}

TEST_CASE("annotations: @key and extensibility recorded, others ignored", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(R"(
    @appendable struct A { @key long id; @key(FALSE) long other; @unit("m") @range(min=0, max=10) double d; };
    @mutable struct B { long x; };
    @extensibility(FINAL) @topic struct C { long x; };
    @extensibility(APPENDABLE) @nested(TRUE) struct D { @id(3) @default(5) long x; };
  )");
  const fi::StructDef& a = types.get_struct("A");
  CHECK(a.extensibility == fi::Extensibility::kAppendable);
  CHECK(member(a, "id").key);
  CHECK_FALSE(member(a, "other").key);
  CHECK_FALSE(member(a, "d").key);
  CHECK(types.get_struct("B").extensibility == fi::Extensibility::kMutable);
  CHECK(types.get_struct("C").extensibility == fi::Extensibility::kFinal);
  CHECK(types.get_struct("D").extensibility == fi::Extensibility::kAppendable);
}

TEST_CASE("comments and preprocessor lines are skipped", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl(
      "#include \"header.idl\"\n"
      "  #pragma keylist S id\n"
      "/* block\n comment */ struct S { // line comment\n"
      "  long id; /* inline */ long x;\n"
      "};\n");
  CHECK(types.get_struct("S").members.size() == 2);
}

TEST_CASE("lookups of missing names", "[introspection][idl]") {
  const fi::TypeTable types = fi::parse_idl("module m { struct A { long x; }; enum E { X }; };");
  CHECK(types.find_struct("m::E") == nullptr);
  CHECK(types.find_enum("m::E") != nullptr);
  CHECK(types.find_struct("A") == nullptr);
  CHECK_THROWS_WITH(types.get_struct("m::B"), "no struct 'm::B' in the IDL; its structs are: m::A");
}

TEST_CASE("errors name line, column and what was expected", "[introspection][idl]") {
  CHECK(parse_error("struct S {\n  long x\n};") == "idl:3:1: expected ';' after member 'x', found '}'");
  CHECK(parse_error("struct S { long x; }") ==
        "idl:1:21: expected ';' after struct 'S', found the end of the text");
  CHECK(parse_error("module m {\n  struct S { Foo x; };\n};") ==
        "idl:2:14: unknown name 'Foo' (looked for m::Foo, Foo)");
  CHECK(parse_error("struct S { long x; short x; };") == "idl:1:26: duplicate member 'x' in struct 'S'");
  CHECK(parse_error("struct S { long double x; };") ==
        "idl:1:12: 'long double' is not supported (no portable CDR representation)");
  CHECK(parse_error("struct S {\n  @optional long x;\n};") ==
        "idl:2:3: @optional member 'x' of struct 'S' is not supported");
  CHECK(parse_error("union U switch (long) { case 1: long x; };") ==
        "idl:1:1: 'union' declarations are not supported (only module, struct, enum, typedef and const)");
  CHECK(parse_error("struct S { map<long, long> m; };") == "idl:1:12: type 'map' is not supported");
  CHECK(parse_error("struct S {};") == "idl:1:8: struct 'S' has no members; empty structs are not supported");
  CHECK(parse_error("struct S { S self; };") ==
        "idl:1:14: member 'self' has incomplete type 'S' (before its definition ends only sequence<S> may be "
        "used)");
  CHECK(parse_error("struct N;\nstruct S { long x; };") ==
        "idl:1:8: struct 'N' is forward-declared but never defined");
  CHECK(parse_error("struct S { long x[0]; };") ==
        "idl:1:19: array dimension must be between 1 and 4294967295, got 0");
  CHECK(parse_error("const octet O = 256;") ==
        "idl:1:17: value 256 of constant 'O' is out of range for octet");
  CHECK(parse_error("const long N = 1 / (2 - 2);") == "idl:1:18: division by zero in constant expression");
  CHECK(parse_error("struct S { long x; };\nmodule m { };\nstruct S { long y; };") ==
        "idl:3:8: 'S' is already declared at idl:1:8");
  CHECK(parse_error("enum E { A, B, };") == "idl:1:16: expected an enumerator name, found '}'");
  CHECK(parse_error("enum E { A, @value(0) B };") ==
        "idl:1:23: enumerators 'A' and 'B' of enum 'E' have the same value 0");
  CHECK(parse_error("struct S { long x; }; $") == "idl:1:23: unexpected character '$'");
  CHECK(parse_error("/* never closed\nstruct S { long x; };") == "idl:1:1: unterminated comment '/*'");
  CHECK(parse_error("const string S = \"abc;") == "idl:1:18: unterminated string literal");
  CHECK(parse_error("module m { struct S { long x; }; };\nstruct T { m::S::x y; };") ==
        "idl:2:12: unknown name 'm::S::x' (looked for m::S::x)");
  CHECK(parse_error("const long N = 3;\nstruct S { N x; };") == "idl:2:12: 'N' is a constant, not a type");
  CHECK(parse_error("struct S { sequence<long x; };") ==
        "idl:1:26: expected '>' closing 'sequence<', found 'x'");
  CHECK(parse_error("struct S { long x; }; # late") == "idl:1:23: unexpected character '#'");
  CHECK(parse_error("struct S { unsigned x; };") ==
        "idl:1:21: expected 'short' or 'long' after 'unsigned', found 'x'");
  CHECK(parse_error("@extensibility(SOMETIMES) struct S { long x; };") ==
        "idl:1:1: unknown extensibility 'SOMETIMES' (expected FINAL, APPENDABLE or MUTABLE)");
  CHECK(parse_error("module a { module b { struct S { long x; };") ==
        "idl:1:44: expected '}' closing module 'a::b', found the end of the text");
  CHECK(parse_error("struct S { long module; };") == "idl:1:17: expected a member name, found 'module'");
}

TEST_CASE("errors use the given source name", "[introspection][idl]") {
  CHECK_THROWS_WITH(fi::parse_idl("struct", "point_cloud.idl"),
                    "point_cloud.idl:1:7: expected a struct name after 'struct', found the end of the text");
}

TEST_CASE("nesting is limited so hostile IDL cannot exhaust the stack", "[introspection][idl]") {
  std::string deep_modules;
  for (int i = 0; i < 100; ++i) deep_modules += "module m" + std::to_string(i) + " { ";
  CHECK_THROWS_WITH(fi::parse_idl(deep_modules), Catch::Contains("nesting deeper than 64 levels"));

  std::string deep_sequence = "struct S { ";
  for (int i = 0; i < 100; ++i) deep_sequence += "sequence<";
  CHECK_THROWS_WITH(fi::parse_idl(deep_sequence), Catch::Contains("nesting deeper than 64 levels"));

  std::string deep_expression = "const long N = ";
  for (int i = 0; i < 100000; ++i) deep_expression += "-(";
  CHECK_THROWS_WITH(fi::parse_idl(deep_expression), Catch::Contains("nesting deeper than 64 levels"));

  // Typedef chains nest arrays without nesting the text.
  std::string typedef_chain = "typedef long T0;\n";
  for (int i = 1; i < 100; ++i) {
    typedef_chain += "typedef T" + std::to_string(i - 1) + " T" + std::to_string(i) + "[1];\n";
  }
  CHECK_THROWS_WITH(fi::parse_idl(typedef_chain),
                    Catch::Contains("type nests sequences and arrays deeper than 64 levels"));
}
