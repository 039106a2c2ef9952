#include "core/introspection/idl_parser.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "core/introspection/idl_lexer.h"

namespace flisp::introspection {

IdlError::IdlError(const std::string& source, int line, int column, const std::string& message)
    : std::runtime_error(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message),
      line_(line),
      column_(column),
      message_(message) {}

namespace {

using Kind = IdlToken::Kind;
using SpecPtr = std::shared_ptr<const TypeSpec>;

/// Words that cannot name a declaration or member.
const std::set<std::string, std::less<>> kKeywords = {
    "module", "struct", "enum",     "typedef", "const",   "sequence",  "string", "wstring",
    "union",  "switch", "case",     "default", "boolean", "char",      "wchar",  "octet",
    "short",  "long",   "unsigned", "float",   "double",  "fixed",     "any",    "Object",
    "int8",   "uint8",  "int16",    "uint16",  "int32",   "uint32",    "int64",  "uint64",
    "map",    "TRUE",   "FALSE",    "void",    "native",  "interface", "bitset", "bitmask"};

/// Declarations of IDL that carry no data type we can decode.
const std::set<std::string, std::less<>> kUnsupportedDeclarations = {
    "union",  "bitset",   "bitmask",   "interface", "valuetype",  "exception",
    "native", "abstract", "local",     "custom",    "eventtype",  "component",
    "home",   "porttype", "connector", "typeid",    "typeprefix", "import"};

struct Annotation {
  std::string name;                   ///< without '@', e.g. "key", "extensibility"
  std::string args;                   ///< argument tokens joined by spaces, "" when none
  std::optional<std::int64_t> value;  ///< the argument of @value(...)
  int line = 0;
  int column = 0;
};

const Annotation* find_annotation(const std::vector<Annotation>& annotations, std::string_view name) {
  for (const Annotation& annotation : annotations) {
    if (annotation.name == name) return &annotation;
  }
  return nullptr;
}

/// @key, @key(TRUE): true; @key(FALSE) or no @key: false.
bool annotation_is_set(const std::vector<Annotation>& annotations, std::string_view name) {
  const Annotation* annotation = find_annotation(annotations, name);
  return annotation != nullptr && annotation->args != "FALSE";
}

bool is_integer_primitive(const TypeSpec& type) {
  if (type.kind != TypeSpec::Kind::kPrimitive) return false;
  switch (type.primitive) {
    case Primitive::kOctet:
    case Primitive::kInt8:
    case Primitive::kUint8:
    case Primitive::kInt16:
    case Primitive::kUint16:
    case Primitive::kInt32:
    case Primitive::kUint32:
    case Primitive::kInt64:
    case Primitive::kUint64: return true;
    default: return false;
  }
}

/// Range of an integer primitive, as int64 (uint64 is limited to INT64_MAX).
std::pair<std::int64_t, std::int64_t> integer_range(Primitive primitive) {
  switch (primitive) {
    case Primitive::kInt8: return {INT8_MIN, INT8_MAX};
    case Primitive::kOctet:
    case Primitive::kUint8: return {0, UINT8_MAX};
    case Primitive::kInt16: return {INT16_MIN, INT16_MAX};
    case Primitive::kUint16: return {0, UINT16_MAX};
    case Primitive::kInt32: return {INT32_MIN, INT32_MAX};
    case Primitive::kUint32: return {0, UINT32_MAX};
    case Primitive::kUint64: return {0, INT64_MAX};
    default: return {INT64_MIN, INT64_MAX};
  }
}

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  return a > std::numeric_limits<std::uint64_t>::max() - b ? std::numeric_limits<std::uint64_t>::max()
                                                           : a + b;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source)
      : source_(source), tokens_(tokenize_idl(text, source)) {}

  TypeTable run() {
    while (!at_end()) parse_definition();
    for (const auto& [name, forward] : forward_declared_) {
      fail_at(forward.second, "struct '" + name + "' is forward-declared but never defined");
    }
    return std::move(table_);
  }

 private:
  // ---- tokens -------------------------------------------------------------

  const IdlToken& peek() const { return tokens_[pos_]; }
  bool at_end() const { return peek().kind == Kind::kEnd; }

  /// True when the next token is this punctuation or keyword.
  bool is(std::string_view text) const {
    const IdlToken& token = peek();
    return (token.kind == Kind::kPunct || token.kind == Kind::kIdentifier) && token.text == text;
  }

  bool accept(std::string_view text) {
    if (!is(text)) return false;
    ++pos_;
    return true;
  }

  void expect(std::string_view text, const std::string& context) {
    if (!accept(text)) fail_here("expected '" + std::string(text) + "' " + context);
  }

  /// Consumes one '>', splitting a '>>' token (as in sequence<sequence<long>>).
  void expect_close_angle(const std::string& context) {
    IdlToken& token = tokens_[pos_];
    if (token.kind == Kind::kPunct && token.text == ">>") {
      token.text = ">";
      ++token.column;
      return;
    }
    expect(">", context);
  }

  std::string expect_identifier(const std::string& what) {
    const IdlToken& token = peek();
    if (token.kind != Kind::kIdentifier || kKeywords.count(token.text) != 0) fail_here("expected " + what);
    ++pos_;
    return token.text;
  }

  [[noreturn]] void fail_at(const IdlToken& token, const std::string& message) const {
    throw IdlError(source_, token.line, token.column, message);
  }
  [[noreturn]] void fail_at(int line, int column, const std::string& message) const {
    throw IdlError(source_, line, column, message);
  }

  /// Fails at the next token, naming it.
  [[noreturn]] void fail_here(const std::string& message) const {
    const IdlToken& token = peek();
    fail_at(token, message + (token.kind == Kind::kEnd ? ", found the end of the text"
                                                       : ", found '" + token.text + "'"));
  }

  /// Bounds the recursion of the parser (and of TypeSpec nesting) on hostile input.
  class DepthGuard {
   public:
    DepthGuard(Parser& parser, const IdlToken& at) : parser_(parser) {
      if (++parser_.depth_ > kMaxIdlNesting) {
        parser_.fail_at(at, "nesting deeper than " + std::to_string(kMaxIdlNesting) + " levels");
      }
    }
    ~DepthGuard() { --parser_.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;

   private:
    Parser& parser_;
  };

  // ---- names --------------------------------------------------------------

  /// `name` declared in the current module: "flisp::msg::Header".
  std::string scoped(const std::string& name) const {
    std::string result;
    for (const std::string& module : scope_) result += module + "::";
    return result + name;
  }

  void check_new_name(const std::string& name, const IdlToken& token) {
    if (!table_.contains(name)) return;
    const auto& [line, column] = declared_at_.at(name);
    fail_at(token, "'" + name + "' is already declared at " + source_ + ":" + std::to_string(line) + ":" +
                       std::to_string(column));
  }

  void record_declaration(const std::string& name, const IdlToken& token) {
    declared_at_[name] = {token.line, token.column};
  }

  /// Parses `a::b`, `::a::b` or `b` and returns the fully scoped name it refers
  /// to, trying the current module, then each enclosing one, then the global scope.
  std::string parse_and_resolve_name(const std::string& what) {
    const IdlToken& start = peek();
    const bool absolute = accept("::");
    std::string written = expect_identifier(what);
    while (accept("::")) written += "::" + expect_identifier("a name after '::'");
    if (absolute) {
      if (table_.contains(written)) return written;
      fail_at(start, "unknown name '::" + written + "'");
    }
    std::vector<std::string> tried;
    for (std::size_t depth = scope_.size() + 1; depth-- > 0;) {
      std::string candidate;
      for (std::size_t i = 0; i < depth; ++i) candidate += scope_[i] + "::";
      candidate += written;
      if (table_.contains(candidate)) return candidate;
      tried.push_back(candidate);
    }
    std::string list;
    for (const std::string& name : tried) list += (list.empty() ? "" : ", ") + name;
    fail_at(start, "unknown name '" + written + "' (looked for " + list + ")");
  }

  // ---- declarations ---------------------------------------------------------

  void parse_definition() {
    const std::vector<Annotation> annotations = parse_annotations();
    const IdlToken& keyword = peek();
    if (accept("module")) {
      parse_module(keyword);
    } else if (accept("struct")) {
      parse_struct(annotations);
    } else if (accept("enum")) {
      parse_enum();
    } else if (accept("typedef")) {
      parse_typedef();
    } else if (accept("const")) {
      parse_const();
    } else if (keyword.kind == Kind::kIdentifier && kUnsupportedDeclarations.count(keyword.text) != 0) {
      fail_at(keyword, "'" + keyword.text +
                           "' declarations are not supported (only module, struct, enum, typedef and const)");
    } else {
      fail_here("expected a declaration (module, struct, enum, typedef or const)");
    }
  }

  void parse_module(const IdlToken& keyword) {
    const DepthGuard guard(*this, keyword);
    const std::string name = expect_identifier("a module name after 'module'");
    expect("{", "after module '" + name + "'");
    const std::string full_name = scoped(name);
    scope_.push_back(name);
    while (!is("}")) {
      if (at_end()) fail_here("expected '}' closing module '" + full_name + "'");
      parse_definition();
    }
    ++pos_;
    scope_.pop_back();
    expect(";", "after module '" + name + "'");
  }

  void parse_struct(const std::vector<Annotation>& annotations) {
    const IdlToken& name_token = peek();
    const std::string name = scoped(expect_identifier("a struct name after 'struct'"));
    if (accept(";")) {
      declare_forward(name, name_token);
      return;
    }
    StructDef& def = begin_struct(name, name_token);
    def.extensibility = extensibility_of(annotations);
    if (accept(":")) {
      const IdlToken& base_token = peek();
      const StructDef* base = table_.find_struct(parse_and_resolve_name("a base struct name after ':'"));
      if (base == nullptr) fail_at(base_token, "the base of struct '" + name + "' must be a struct");
      if (incomplete_.count(base) != 0) {
        fail_at(base_token, "base struct '" + base->name + "' of '" + name + "' is not defined yet");
      }
      def.base = base;
    }
    expect("{", "after struct '" + name + "'");
    while (!accept("}")) {
      if (at_end()) fail_here("expected '}' closing struct '" + name + "'");
      parse_member(def);
    }
    if (def.members.empty() && def.base == nullptr) {
      fail_at(name_token, "struct '" + name + "' has no members; empty structs are not supported");
    }
    def.min_wire_size = def.base ? def.base->min_wire_size : 0;
    for (const Member& member : def.members) {
      def.min_wire_size = saturating_add(def.min_wire_size, min_wire_size(*member.type));
    }
    incomplete_.erase(&def);
    expect(";", "after struct '" + name + "'");
  }

  void declare_forward(const std::string& name, const IdlToken& token) {
    if (table_.find_struct(name) != nullptr) return;  // repeated forward declaration, or after the definition
    check_new_name(name, token);
    StructDef& def = table_.add_struct(name);
    record_declaration(name, token);
    incomplete_.insert(&def);
    forward_declared_.emplace(name, std::make_pair(&def, token));
  }

  /// The StructDef to fill: a forward-declared one or a new one. It stays
  /// incomplete (usable only in sequences) until its closing brace.
  StructDef& begin_struct(const std::string& name, const IdlToken& token) {
    if (const auto forward = forward_declared_.find(name); forward != forward_declared_.end()) {
      StructDef& def = *forward->second.first;
      forward_declared_.erase(forward);
      record_declaration(name, token);
      return def;
    }
    check_new_name(name, token);
    StructDef& def = table_.add_struct(name);
    record_declaration(name, token);
    incomplete_.insert(&def);
    return def;
  }

  Extensibility extensibility_of(const std::vector<Annotation>& annotations) const {
    Extensibility result = Extensibility::kFinal;
    for (const Annotation& annotation : annotations) {
      std::string kind = annotation.name;
      if (kind == "extensibility") {
        kind = annotation.args;
        std::transform(kind.begin(), kind.end(), kind.begin(),
                       [](char c) { return static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c); });
        if (kind != "final" && kind != "appendable" && kind != "mutable") {
          fail_at(annotation.line, annotation.column,
                  "unknown extensibility '" + annotation.args + "' (expected FINAL, APPENDABLE or MUTABLE)");
        }
      }
      if (kind == "final") result = Extensibility::kFinal;
      if (kind == "appendable") result = Extensibility::kAppendable;
      if (kind == "mutable") result = Extensibility::kMutable;
    }
    return result;
  }

  void parse_member(StructDef& def) {
    const std::vector<Annotation> annotations = parse_annotations();
    const SpecPtr type = parse_type_spec();
    std::string name;
    do {
      const IdlToken& name_token = peek();
      name = expect_identifier("a member name");
      const SpecPtr member_type = parse_array_dimensions(type);
      check_complete(*member_type, name_token, "member '" + name + "'");
      if (has_member(def, name))
        fail_at(name_token, "duplicate member '" + name + "' in struct '" + def.name + "'");
      if (annotation_is_set(annotations, "optional")) {
        const Annotation& optional = *find_annotation(annotations, "optional");
        fail_at(optional.line, optional.column,
                "@optional member '" + name + "' of struct '" + def.name + "' is not supported");
      }
      def.members.push_back({name, member_type, annotation_is_set(annotations, "key")});
    } while (accept(","));
    expect(";", "after member '" + name + "'");
  }

  static bool has_member(const StructDef& def, const std::string& name) {
    for (const StructDef* s = &def; s != nullptr; s = s->base) {
      for (const Member& member : s->members) {
        if (member.name == name) return true;
      }
    }
    return false;
  }

  /// A struct still being defined (or only forward-declared) can be used only
  /// as a sequence element.
  void check_complete(const TypeSpec& type, const IdlToken& token, const std::string& what) const {
    const TypeSpec* element = &type;
    while (element->kind == TypeSpec::Kind::kArray) element = element->element.get();
    if (element->kind == TypeSpec::Kind::kStruct && incomplete_.count(element->struct_def) != 0) {
      fail_at(token, what + " has incomplete type '" + element->struct_def->name +
                         "' (before its definition ends only sequence<" + element->struct_def->name +
                         "> may be used)");
    }
  }

  void parse_enum() {
    const IdlToken& name_token = peek();
    const std::string name = scoped(expect_identifier("an enum name after 'enum'"));
    check_new_name(name, name_token);
    EnumDef& def = table_.add_enum(name);
    record_declaration(name, name_token);
    expect("{", "after enum '" + name + "'");
    std::int64_t next = 0;
    std::string enumerator;
    do {
      const std::vector<Annotation> annotations = parse_annotations();
      const IdlToken& token = peek();
      enumerator = expect_identifier("an enumerator name");
      std::int64_t value = next;
      if (const Annotation* explicit_value = find_annotation(annotations, "value")) {
        if (!explicit_value->value)
          fail_at(token, "@value of enumerator '" + enumerator + "' needs an argument");
        value = *explicit_value->value;
      }
      if (value < INT32_MIN || value > static_cast<std::int64_t>(UINT32_MAX)) {
        fail_at(token, "value " + std::to_string(value) + " of enumerator '" + enumerator +
                           "' does not fit in 32 bits");
      }
      for (const Enumerator& other : def.enumerators) {
        if (other.name == enumerator)
          fail_at(token, "duplicate enumerator '" + enumerator + "' in enum '" + name + "'");
        if (other.value == static_cast<std::uint32_t>(value)) {
          fail_at(token, "enumerators '" + other.name + "' and '" + enumerator + "' of enum '" + name +
                             "' have the same value " + std::to_string(value));
        }
      }
      def.enumerators.push_back({enumerator, static_cast<std::uint32_t>(value)});
      next = value + 1;
    } while (accept(","));
    expect("}", "or ',' after enumerator '" + enumerator + "'");
    expect(";", "after enum '" + name + "'");
  }

  void parse_typedef() {
    const SpecPtr type = parse_type_spec();
    std::string name;
    do {
      const IdlToken& name_token = peek();
      name = scoped(expect_identifier("a typedef name"));
      check_new_name(name, name_token);
      const SpecPtr aliased = parse_array_dimensions(type);
      table_.add_typedef(name).type = aliased;
      record_declaration(name, name_token);
    } while (accept(","));
    expect(";", "after typedef '" + name + "'");
  }

  void parse_const() {
    const IdlToken& type_token = peek();
    const SpecPtr type = parse_type_spec();
    const IdlToken& name_token = peek();
    const std::string name = scoped(expect_identifier("a constant name"));
    check_new_name(name, name_token);
    expect("=", "after constant '" + name + "'");
    const std::size_t start = pos_;
    std::optional<std::int64_t> integer;
    if (is_integer_primitive(*type)) {
      integer = parse_const_expr();
      const auto [low, high] = integer_range(type->primitive);
      if (*integer < low || *integer > high) {
        fail_at(tokens_[start], "value " + std::to_string(*integer) + " of constant '" + name +
                                    "' is out of range for " + describe(*type));
      }
    } else if (type->kind == TypeSpec::Kind::kPrimitive || type->kind == TypeSpec::Kind::kString ||
               type->kind == TypeSpec::Kind::kWstring || type->kind == TypeSpec::Kind::kEnum) {
      if (is(";")) fail_here("expected a value for constant '" + name + "'");
      while (!is(";") && !at_end()) ++pos_;
    } else {
      fail_at(type_token, "constants of type " + describe(*type) + " are not supported");
    }
    ConstDef& def = table_.add_const(name);
    record_declaration(name, name_token);
    def.type = type;
    def.integer = integer;
    for (std::size_t i = start; i < pos_; ++i) def.value_text += (i == start ? "" : " ") + tokens_[i].text;
    expect(";", "after constant '" + name + "'");
  }

  // ---- annotations ----------------------------------------------------------

  std::vector<Annotation> parse_annotations() {
    std::vector<Annotation> annotations;
    while (is("@")) {
      Annotation annotation;
      annotation.line = peek().line;
      annotation.column = peek().column;
      ++pos_;
      if (is("annotation")) fail_here("annotation declarations are not supported");
      // Annotation names may be keywords (@default), so take any identifier.
      do {
        if (peek().kind != Kind::kIdentifier) fail_here("expected an annotation name after '@'");
        annotation.name += (annotation.name.empty() ? "" : "::") + peek().text;
        ++pos_;
      } while (accept("::"));
      if (is("(")) {
        const IdlToken& open = peek();
        ++pos_;
        if (annotation.name == "value") {
          annotation.value = parse_const_expr();
          expect(")", "closing @value(");
        } else {
          skip_annotation_arguments(annotation, open);
        }
      }
      annotations.push_back(std::move(annotation));
    }
    return annotations;
  }

  void skip_annotation_arguments(Annotation& annotation, const IdlToken& open) {
    int depth = 1;
    while (true) {
      if (at_end()) fail_at(open, "unterminated arguments of @" + annotation.name);
      if (is("(")) ++depth;
      if (is(")") && --depth == 0) break;
      annotation.args += (annotation.args.empty() ? "" : " ") + peek().text;
      ++pos_;
    }
    ++pos_;
  }

  // ---- types ----------------------------------------------------------------

  static SpecPtr make_primitive(Primitive primitive) {
    auto spec = std::make_shared<TypeSpec>();
    spec->kind = TypeSpec::Kind::kPrimitive;
    spec->primitive = primitive;
    return spec;
  }

  std::optional<Primitive> parse_primitive() {
    static const std::map<std::string, Primitive, std::less<>> kSingleWord = {
        {"boolean", Primitive::kBool},  {"char", Primitive::kChar},      {"wchar", Primitive::kWchar},
        {"octet", Primitive::kOctet},   {"int8", Primitive::kInt8},      {"uint8", Primitive::kUint8},
        {"int16", Primitive::kInt16},   {"uint16", Primitive::kUint16},  {"int32", Primitive::kInt32},
        {"uint32", Primitive::kUint32}, {"int64", Primitive::kInt64},    {"uint64", Primitive::kUint64},
        {"float", Primitive::kFloat32}, {"double", Primitive::kFloat64}, {"short", Primitive::kInt16}};
    const IdlToken& token = peek();
    if (token.kind != Kind::kIdentifier) return std::nullopt;
    if (const auto it = kSingleWord.find(token.text); it != kSingleWord.end()) {
      ++pos_;
      return it->second;
    }
    if (accept("long")) {
      if (is("double")) fail_at(token, "'long double' is not supported (no portable CDR representation)");
      return accept("long") ? Primitive::kInt64 : Primitive::kInt32;
    }
    if (accept("unsigned")) {
      if (accept("short")) return Primitive::kUint16;
      if (accept("long")) return accept("long") ? Primitive::kUint64 : Primitive::kUint32;
      fail_here("expected 'short' or 'long' after 'unsigned'");
    }
    return std::nullopt;
  }

  SpecPtr parse_type_spec() {
    const IdlToken& token = peek();
    if (token.kind != Kind::kIdentifier && !is("::")) fail_here("expected a type");
    if (const std::optional<Primitive> primitive = parse_primitive()) return make_primitive(*primitive);
    if (accept("string")) return parse_string_spec(TypeSpec::Kind::kString, "string");
    if (accept("wstring")) return parse_string_spec(TypeSpec::Kind::kWstring, "wstring");
    if (accept("sequence")) return parse_sequence_spec(token);
    static const std::set<std::string, std::less<>> kUnsupportedTypes = {"fixed",     "any", "Object",
                                                                         "ValueBase", "map", "void"};
    if (kUnsupportedTypes.count(token.text) != 0)
      fail_at(token, "type '" + token.text + "' is not supported");
    const std::string name = parse_and_resolve_name("a type");
    if (const StructDef* def = table_.find_struct(name)) {
      auto spec = std::make_shared<TypeSpec>();
      spec->kind = TypeSpec::Kind::kStruct;
      spec->struct_def = def;
      return spec;
    }
    if (const EnumDef* def = table_.find_enum(name)) {
      auto spec = std::make_shared<TypeSpec>();
      spec->kind = TypeSpec::Kind::kEnum;
      spec->enum_def = def;
      return spec;
    }
    if (const TypedefDef* def = table_.find_typedef(name)) return def->type;
    fail_at(token, "'" + name + "' is a constant, not a type");
  }

  SpecPtr parse_string_spec(TypeSpec::Kind kind, const std::string& keyword) {
    auto spec = std::make_shared<TypeSpec>();
    spec->kind = kind;
    if (accept("<")) {
      spec->bound = parse_bound_in_angle(keyword + " bound");
      expect_close_angle("closing '" + keyword + "<'");
    }
    return spec;
  }

  SpecPtr parse_sequence_spec(const IdlToken& keyword) {
    const DepthGuard guard(*this, keyword);
    expect("<", "after 'sequence'");
    auto spec = std::make_shared<TypeSpec>();
    spec->kind = TypeSpec::Kind::kSequence;
    spec->element = parse_type_spec();
    spec->nesting = spec->element->nesting + 1;
    check_nesting(*spec, keyword);
    if (accept(",")) spec->bound = parse_bound_in_angle("sequence bound");
    expect_close_angle("closing 'sequence<'");
    return spec;
  }

  /// Wraps `element` in the array dimensions that follow a declarator name:
  /// `x[2][3]` is an array of 2 arrays of 3.
  SpecPtr parse_array_dimensions(const SpecPtr& element) {
    std::vector<std::pair<std::uint32_t, const IdlToken*>> dimensions;
    while (is("[")) {
      const IdlToken& open = peek();
      ++pos_;
      dimensions.emplace_back(parse_bound("array dimension"), &open);
      expect("]", "after array dimension");
    }
    SpecPtr spec = element;
    for (auto it = dimensions.rbegin(); it != dimensions.rend(); ++it) {
      auto array = std::make_shared<TypeSpec>();
      array->kind = TypeSpec::Kind::kArray;
      array->length = it->first;
      array->element = spec;
      array->nesting = spec->nesting + 1;
      check_nesting(*array, *it->second);
      spec = array;
    }
    return spec;
  }

  /// Typedef chains can nest containers without nesting the text.
  void check_nesting(const TypeSpec& spec, const IdlToken& token) const {
    if (spec.nesting > kMaxIdlNesting) {
      fail_at(token,
              "type nests sequences and arrays deeper than " + std::to_string(kMaxIdlNesting) + " levels");
    }
  }

  // ---- constant expressions -------------------------------------------------

  /// A bound or array dimension: a constant expression in 1..2^32-1.
  std::uint32_t parse_bound(const std::string& what) {
    const IdlToken& start = peek();
    const std::int64_t value = parse_const_expr();
    if (value < 1 || value > static_cast<std::int64_t>(UINT32_MAX)) {
      fail_at(start, what + " must be between 1 and 4294967295, got " + std::to_string(value));
    }
    return static_cast<std::uint32_t>(value);
  }

  /// As parse_bound, where a '>>' closes angle brackets instead of shifting.
  std::uint32_t parse_bound_in_angle(const std::string& what) {
    const bool saved = in_angle_;
    in_angle_ = true;
    const std::uint32_t bound = parse_bound(what);
    in_angle_ = saved;
    return bound;
  }

  /// An integer constant expression with IDL's operators and precedence.
  std::int64_t parse_const_expr() { return parse_binary(0); }

  std::int64_t parse_binary(int level) {
    static const std::vector<std::vector<std::string_view>> kLevels = {
        {"|"}, {"^"}, {"&"}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    if (level == static_cast<int>(kLevels.size())) return parse_unary();
    std::int64_t left = parse_binary(level + 1);
    while (true) {
      const IdlToken& op = peek();
      const auto& operators = kLevels[level];
      if (op.kind != Kind::kPunct ||
          std::find(operators.begin(), operators.end(), op.text) == operators.end()) {
        return left;
      }
      if (op.text == ">>" && in_angle_) return left;
      ++pos_;
      left = apply(op, left, parse_binary(level + 1));
    }
  }

  std::int64_t apply(const IdlToken& op, std::int64_t left, std::int64_t right) const {
    std::int64_t result = 0;
    bool overflow = false;
    const char c = op.text[0];
    if (c == '|') return left | right;
    if (c == '^') return left ^ right;
    if (c == '&') return left & right;
    if (c == '+') overflow = __builtin_add_overflow(left, right, &result);
    if (c == '-') overflow = __builtin_sub_overflow(left, right, &result);
    if (c == '*') overflow = __builtin_mul_overflow(left, right, &result);
    if (c == '/' || c == '%') {
      if (right == 0) fail_at(op, "division by zero in constant expression");
      if (left == INT64_MIN && right == -1) {
        overflow = true;
      } else {
        result = c == '/' ? left / right : left % right;
      }
    }
    if (c == '<' || c == '>') {
      if (right < 0 || right > 63)
        fail_at(op, "shift by " + std::to_string(right) + " is out of range 0..63");
      if (c == '>') return left >> right;
      result = static_cast<std::int64_t>(static_cast<std::uint64_t>(left) << right);
      overflow = (result >> right) != left;
    }
    if (overflow) fail_at(op, "constant expression overflows a 64-bit signed integer");
    return result;
  }

  std::int64_t parse_unary() {
    const IdlToken& token = peek();
    const DepthGuard guard(*this, token);
    if (accept("-")) {
      const std::int64_t value = parse_unary();
      if (value == INT64_MIN) fail_at(token, "constant expression overflows a 64-bit signed integer");
      return -value;
    }
    if (accept("+")) return parse_unary();
    if (accept("~")) return ~parse_unary();
    return parse_primary();
  }

  std::int64_t parse_primary() {
    const IdlToken& token = peek();
    if (accept("(")) {
      const bool saved = in_angle_;
      in_angle_ = false;
      const std::int64_t value = parse_const_expr();
      in_angle_ = saved;
      expect(")", "closing '('");
      return value;
    }
    if (token.kind == Kind::kInteger) {
      if (token.integer > static_cast<std::uint64_t>(INT64_MAX)) {
        fail_at(token, "integer " + token.text + " exceeds the supported range (2^63 - 1)");
      }
      ++pos_;
      return static_cast<std::int64_t>(token.integer);
    }
    if ((token.kind == Kind::kIdentifier && kKeywords.count(token.text) == 0) || is("::")) {
      const std::string name = parse_and_resolve_name("a constant name");
      const ConstDef* def = table_.find_const(name);
      if (def == nullptr || !def->integer) fail_at(token, "'" + name + "' is not an integer constant");
      return *def->integer;
    }
    fail_here("expected an integer constant expression");
  }

  std::string source_;
  std::vector<IdlToken> tokens_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  bool in_angle_ = false;  ///< parsing a bound inside <...>
  std::vector<std::string> scope_;
  TypeTable table_;
  std::map<std::string, std::pair<int, int>> declared_at_;
  std::set<const StructDef*> incomplete_;  ///< forward-declared or still being defined
  /// Declared with `struct X;` and not defined yet, by name.
  std::map<std::string, std::pair<StructDef*, IdlToken>> forward_declared_;
};

}  // namespace

TypeTable parse_idl(std::string_view text, const std::string& source) { return Parser(text, source).run(); }

}  // namespace flisp::introspection
