// The one way the planner's parameter structs validate themselves: ParamCheck runs
// a validate()'s checks in order and keeps the first problem, worded as
//   "<group>.<field> = <value> is outside [lo, hi] <unit>"   (or "(lo, hi]").
#pragma once

#include <cstddef>
#include <string>

namespace flisp::ugv {

/// Records the first failed check of a parameter struct; later checks do nothing.
/// Numbers (values and bounds) are printed as std::ostream prints a double by
/// default: 6 significant digits, "nan", "inf". An empty unit adds nothing, any
/// other is appended after one space.
/// @code
///   std::string StepLossParams::validate() const {
///     ParamCheck check("step_loss");
///     check.range("shrink_threshold_m", shrink_threshold_m, 0.0, 100.0, "m");
///     check.count("resume_frames", resume_frames, 1, 1000000);
///     return check.message();  // "" when every check passed
///   }
/// @endcode
class ParamCheck {
 public:
  enum LowEnd { closed_low, open_low };  ///< "[lo, hi]": lo <= value; "(lo, hi]": lo < value

  /// `group` prefixes every field name: "<group>.<field>".
  explicit ParamCheck(std::string group);
  /// Prefixes the fields of the checks that follow with `group` instead.
  void set_group(std::string group);

  /// Fails unless lo <= value <= hi (lo < value <= hi with open_low) and value is
  /// finite; NaN and infinities always fail.
  void range(const char* field, double value, double lo, double hi, const char* unit = "",
             LowEnd low = closed_low);
  /// For an interval range() cannot state, e.g. a bound named after another field:
  /// fails unless `inside` and value is finite, printing `text` as the interval,
  /// verbatim, as in "(min_height_m = 0.2, 100]".
  void interval(bool inside, const char* field, double value, const std::string& text,
                const char* unit = "");
  /// Fails unless lo <= value <= hi; "<group>.<field> = <value> is outside [lo, hi]".
  void count(const char* field, std::size_t value, std::size_t lo, std::size_t hi);
  /// Fails unless `condition`; the problem is `message`, verbatim.
  void require(bool condition, const std::string& message);

  /// True while no check has failed.
  bool ok() const { return message_.empty(); }
  /// The first problem, or "" when every check passed.
  const std::string& message() const { return message_; }

  /// `value` as the messages print it (std::ostream's default for a double), for
  /// building interval() and require() texts.
  static std::string number(double value);

 private:
  void fail(const char* field, const std::string& value, const std::string& bounds,
            const char* unit);

  std::string group_;
  std::string message_;
};

}  // namespace flisp::ugv
