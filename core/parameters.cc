#include "core/parameters.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "core/parameter_tree.h"

namespace flisp::core {

namespace {

using ValuePtr = std::variant<bool*, int32_t*, uint32_t*, int64_t*, uint64_t*, double*,
                              std::string*, std::vector<double>*, std::vector<std::string>*>;

template <class T>
constexpr bool kIsNumber = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
template <class T>
constexpr bool kIsList =
    std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>;

template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, bool>) return "bool";
  if constexpr (std::is_same_v<T, int32_t>) return "int32";
  if constexpr (std::is_same_v<T, uint32_t>) return "uint32";
  if constexpr (std::is_same_v<T, int64_t>) return "int64";
  if constexpr (std::is_same_v<T, uint64_t>) return "uint64";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, std::string>) return "string";
  if constexpr (std::is_same_v<T, std::vector<double>>) return "double[]";
  if constexpr (std::is_same_v<T, std::vector<std::string>>) return "string[]";
}

// Integral values print as integers (1e+07 reads badly in a range), others in
// the shortest form that reads back exactly.
std::string format_number(double value) {
  if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15) {
    return std::to_string(static_cast<int64_t>(value));
  }
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string quoted(const std::string& text) { return "\"" + text + "\""; }

template <class T>
std::string format_value(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, double>) {
    return format_number(value);
  } else if constexpr (kIsNumber<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return quoted(value);
  } else {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      text += (i == 0 ? "" : ", ") + format_value(value[i]);
    }
    return text + "]";
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) text += (i == 0 ? "" : separator) + parts[i];
  return text;
}

// Scalar parsing: YAML plain scalars, strictly (the whole text must be the value).
// Each returns "" on success or what was expected.
std::string parse_scalar(const std::string& text, bool& out) {
  if (text == "true" || text == "True" || text == "TRUE") {
    out = true;
  } else if (text == "false" || text == "False" || text == "FALSE") {
    out = false;
  } else {
    return "expected true or false";
  }
  return "";
}

template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
std::string parse_scalar(const std::string& text, T& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  T value{};
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || begin == end) {
    return std::string("expected ") + (std::is_signed_v<T> ? "an integer" : "an unsigned integer") +
           " in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
           std::to_string(std::numeric_limits<T>::max()) + "]";
  }
  out = value;
  return "";
}

// "nan", ".inf", "-Infinity", ... in any case: YAML's and C's non-finite spellings.
bool is_non_finite_spelling(const std::string& text) {
  std::string word;
  for (const char c : text) word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!word.empty() && (word[0] == '+' || word[0] == '-')) word.erase(0, 1);
  if (!word.empty() && word[0] == '.') word.erase(0, 1);
  return word == "nan" || word == "inf" || word == "infinity";
}

std::string parse_scalar(const std::string& text, double& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto result = std::from_chars(begin, end, value);
  const bool parsed = result.ec == std::errc() && result.ptr == end && begin != end;
  if (parsed && std::isfinite(value)) {
    out = value;
    return "";
  }
  if (result.ec == std::errc::result_out_of_range) return "out of the range of a double";
  return is_non_finite_spelling(text)
             ? "expected a finite number (NaN and infinity are not allowed)"
             : "expected a number";
}

std::string parse_scalar(const std::string& text, std::string& out) {
  out = text;
  return "";
}

struct Field {
  std::string name;
  ValuePtr value;
  bool usable = true;  ///< read without error, so constraints apply
  bool from_config = false;
};

struct Problem {
  SourceLocation where;
  std::string text;
};

}  // namespace

struct ParameterDeclaration::Impl {
  const ParameterTree* tree;
  std::string label;
  std::vector<Field> fields;
  std::vector<ParameterDescription> descriptions;
  std::vector<Problem> problems;

  SourceLocation where(const std::string& key) const {
    if (tree == nullptr) return {};
    return tree->location(tree->has(key) ? key : "");
  }

  void add(const SourceLocation& location, const std::string& text) {
    problems.push_back({location, label.empty() ? text : label + ": " + text});
  }

  /// The value as written in the config, or the default, for messages.
  std::string shown_value(const Field& field) const {
    if (!field.from_config) {
      return std::visit([](auto* value) { return format_value(*value); }, field.value) +
             " (default)";
    }
    if (const auto text = tree->scalar(field.name)) {
      return std::holds_alternative<std::string*>(field.value) ? quoted(*text) : *text;
    }
    if (const auto list = tree->scalar_list(field.name)) return "[" + join(*list, ", ") + "]";
    const std::string kind = tree->kind(field.name);
    return kind == "null" ? "null" : "a " + kind;
  }

  void field_problem(const Field& field, const std::string& text) {
    add(where(field.name), "parameter '" + field.name + "' = " + shown_value(field) + ": " + text);
  }

  /// Reports every key of the config under `group` ("" for the top level, else
  /// "name.") that no declared field or group of fields ("binning" for
  /// "binning.horizon_m") names, and descends into the groups.
  void check_unknown_keys(const std::vector<std::string>& declared, const std::string& group) {
    // The names allowed at this level: declared fields and groups, without the prefix.
    std::vector<std::string> known;
    for (const std::string& name : declared) {
      if (name.compare(0, group.size(), group) != 0) continue;
      const std::string rest = name.substr(group.size());
      const std::string first = rest.substr(0, rest.find('.'));
      if (std::find(known.begin(), known.end(), first) == known.end()) known.push_back(first);
    }
    const std::string parent = group.empty() ? "" : group.substr(0, group.size() - 1);
    for (const std::string& key : tree->keys(parent)) {
      const std::string full = group + key;
      if (const std::size_t dot = key.find('.'); dot != std::string::npos) {
        // Dotted names are how groups are declared, not how they are written:
        // the tree would look for `a: {b: ...}` and never read this key.
        add(tree->location(full), "parameter key '" + full + "' contains '.': write the group as " +
                                      key.substr(0, dot) + ": {" + key.substr(dot + 1) + ": ...}");
        continue;
      }
      if (std::find(declared.begin(), declared.end(), full) != declared.end()) continue;
      const bool is_group = std::any_of(declared.begin(), declared.end(), [&](const std::string& n) {
        return n.compare(0, full.size() + 1, full + ".") == 0;
      });
      if (!is_group) {
        add(tree->location(full),
            "unknown parameter '" + full + "' (" +
                (known.empty() ? std::string("this component has no parameters")
                               : "known" + (group.empty() ? std::string() : " in " + parent) +
                                     ": " + join(known, ", ")) +
                ")");
      } else if (tree->kind(full) != "mapping") {
        add(tree->location(full), "parameter group '" + full +
                                      "' must be a mapping of its parameters, not a " +
                                      tree->kind(full));
      } else {
        check_unknown_keys(declared, full + ".");
      }
    }
  }

  template <class T>
  FieldCheck declare(ParameterDeclaration* owner, const std::string& name, T& value,
                     const std::string& description);

  template <class T>
  void read(Field& field, T& value);

  /// Checks `ok(x)` for a number or each element of a list of numbers.
  template <class Ok>
  void check_numbers(const Field& field, const char* check_name, const std::string& requirement,
                     Ok ok);
};

template <class T>
FieldCheck ParameterDeclaration::Impl::declare(ParameterDeclaration* owner, const std::string& name,
                                               T& value, const std::string& description) {
  for (const Field& existing : fields) {
    if (existing.name == name) {
      throw std::logic_error(label + ": parameter '" + name + "' is declared twice");
    }
  }
  descriptions.push_back({name, type_name<T>(), format_value(value), description, ""});
  fields.push_back({name, &value});
  Field& field = fields.back();
  if (tree != nullptr && tree->has(name)) {
    field.from_config = true;
    read(field, value);
  }
  return FieldCheck(owner, fields.size() - 1);
}

template <class T>
void ParameterDeclaration::Impl::read(Field& field, T& value) {
  const std::string expected = "expected a value of type " + type_name<T>();
  if constexpr (kIsList<T>) {
    const auto list = tree->scalar_list(field.name);
    if (!list) {
      field.usable = false;
      field_problem(field, expected);
      return;
    }
    T parsed(list->size());
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string problem = parse_scalar((*list)[i], parsed[i]);
      if (!problem.empty()) {
        field.usable = false;
        field_problem(field, "element " + std::to_string(i) + ": " + problem);
        return;
      }
    }
    value = std::move(parsed);
  } else {
    const auto text = tree->scalar(field.name);
    const std::string problem = text ? parse_scalar(*text, value) : expected;
    if (!problem.empty()) {
      field.usable = false;
      field_problem(field, problem);
    }
  }
}

template <class Ok>
void ParameterDeclaration::Impl::check_numbers(const Field& field, const char* check_name,
                                               const std::string& requirement, Ok ok) {
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (kIsNumber<T>) {
          if (!ok(static_cast<double>(*value))) field_problem(field, "must be " + requirement);
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::size_t bad = 0;
          std::size_t first_bad = 0;
          for (std::size_t i = 0; i < value->size(); ++i) {
            if (ok((*value)[i])) continue;
            if (bad == 0) first_bad = i;
            ++bad;
          }
          if (bad == 0) return;
          std::string text = "element " + std::to_string(first_bad) + " (" +
                             format_number((*value)[first_bad]) + ") must be " + requirement;
          if (bad > 1) text += " (and " + std::to_string(bad - 1) + " more elements)";
          field_problem(field, text);
        } else {
          throw std::logic_error(std::string("FieldCheck::") + check_name + ": parameter '" +
                                 field.name + "' is a " + type_name<T>() + ", not a number");
        }
      },
      field.value);
}

ParameterDeclaration::ParameterDeclaration(const ParameterTree* tree, std::string component_label)
    : impl_(new Impl{tree, std::move(component_label), {}, {}, {}}) {}

ParameterDeclaration::~ParameterDeclaration() = default;

FieldCheck ParameterDeclaration::field(const std::string& name, bool& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, int32_t& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, uint32_t& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, int64_t& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, uint64_t& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, double& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, std::string& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, std::vector<double>& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}
FieldCheck ParameterDeclaration::field(const std::string& name, std::vector<std::string>& value,
                                       const std::string& description) {
  return impl_->declare(this, name, value, description);
}

void ParameterDeclaration::add_error(const std::string& where_field, const std::string& message) {
  if (!where_field.empty()) {
    impl_->add(impl_->where(where_field), "parameter '" + where_field + "': " + message);
    return;
  }
  // A message that starts with a declared field's name ("binning.horizon_m = -5 is
  // ...") is located where that field was written; the longest name wins.
  std::string named;
  for (const Field& field : impl_->fields) {
    if (field.name.size() > named.size() && message.size() > field.name.size() &&
        message.compare(0, field.name.size(), field.name) == 0 &&
        message[field.name.size()] == ' ') {
      named = field.name;
    }
  }
  impl_->add(impl_->where(named), message);
}

void ParameterDeclaration::finish() {
  Impl& impl = *impl_;
  if (impl.tree != nullptr) {
    std::vector<std::string> declared;
    for (const Field& field : impl.fields) declared.push_back(field.name);
    impl.check_unknown_keys(declared, "");
  }
  if (impl.problems.empty()) return;
  // what() reads "location: problem" for every problem, one per line.
  std::string message = impl.problems.front().text;
  for (std::size_t i = 1; i < impl.problems.size(); ++i) {
    const std::string where = impl.problems[i].where.to_string();
    message +=
        "\n" + (where.empty() ? impl.problems[i].text : where + ": " + impl.problems[i].text);
  }
  throw ConfigError(impl.problems.front().where, message);
}

const std::vector<ParameterDescription>& ParameterDeclaration::descriptions() const {
  return impl_->descriptions;
}

// ---- FieldCheck ---------------------------------------------------------------

namespace {
void append_constraint(ParameterDescription& description, const std::string& text) {
  description.constraint += (description.constraint.empty() ? "" : ", ") + text;
}
}  // namespace

FieldCheck& FieldCheck::range(double min, double max) {
  ParameterDeclaration::Impl& impl = *owner_->impl_;
  const std::string requirement = "in [" + format_number(min) + ", " + format_number(max) + "]";
  append_constraint(impl.descriptions[index_], requirement);
  const Field& field = impl.fields[index_];
  if (field.usable) {
    impl.check_numbers(field, "range", requirement,
                       [min, max](double x) { return x >= min && x <= max; });
  }
  return *this;
}

FieldCheck& FieldCheck::positive() {
  ParameterDeclaration::Impl& impl = *owner_->impl_;
  append_constraint(impl.descriptions[index_], "> 0");
  const Field& field = impl.fields[index_];
  if (field.usable) impl.check_numbers(field, "positive", "> 0", [](double x) { return x > 0; });
  return *this;
}

FieldCheck& FieldCheck::non_empty() {
  ParameterDeclaration::Impl& impl = *owner_->impl_;
  append_constraint(impl.descriptions[index_], "non-empty");
  const Field& field = impl.fields[index_];
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, std::string> || kIsList<T>) {
          if (field.usable && value->empty()) impl.field_problem(field, "must not be empty");
        } else {
          throw std::logic_error("FieldCheck::non_empty: parameter '" + field.name + "' is a " +
                                 type_name<T>() + ", not a string or list");
        }
      },
      field.value);
  return *this;
}

FieldCheck& FieldCheck::one_of(const std::vector<std::string>& choices) {
  ParameterDeclaration::Impl& impl = *owner_->impl_;
  const std::string requirement = "one of {" + join(choices, ", ") + "}";
  append_constraint(impl.descriptions[index_], requirement);
  const Field& field = impl.fields[index_];
  const auto allowed = [&choices](const std::string& text) {
    for (const std::string& choice : choices) {
      if (choice == text) return true;
    }
    return false;
  };
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (std::is_same_v<T, std::string>) {
          if (field.usable && !allowed(*value)) impl.field_problem(field, "must be " + requirement);
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          for (std::size_t i = 0; field.usable && i < value->size(); ++i) {
            if (allowed((*value)[i])) continue;
            impl.field_problem(field, "element " + std::to_string(i) + " (" + quoted((*value)[i]) +
                                          ") must be " + requirement);
            break;
          }
        } else {
          throw std::logic_error("FieldCheck::one_of: parameter '" + field.name + "' is a " +
                                 type_name<T>() + ", not a string");
        }
      },
      field.value);
  return *this;
}

FieldCheck& FieldCheck::size(std::size_t n) {
  ParameterDeclaration::Impl& impl = *owner_->impl_;
  append_constraint(impl.descriptions[index_], std::to_string(n) + " elements");
  const Field& field = impl.fields[index_];
  std::visit(
      [&](auto* value) {
        using T = std::remove_pointer_t<decltype(value)>;
        if constexpr (kIsList<T>) {
          if (field.usable && value->size() != n) {
            impl.field_problem(field, "must have exactly " + std::to_string(n) + " elements, not " +
                                          std::to_string(value->size()));
          }
        } else {
          throw std::logic_error("FieldCheck::size: parameter '" + field.name + "' is a " +
                                 type_name<T>() + ", not a list");
        }
      },
      field.value);
  return *this;
}

}  // namespace flisp::core
