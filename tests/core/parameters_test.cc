#include "core/parameters.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/parameter_tree.h"

using flisp::core::ConfigError;
using flisp::core::describe_parameters;
using flisp::core::ParameterDescription;
using flisp::core::ParameterTree;
using flisp::core::read_parameters;

namespace {

struct SourceParams {
  double rate_hz = 10.0;
  uint32_t points = 1000;
  int32_t offset = -1;
  int64_t big = 0;
  uint64_t seed = 42;
  bool enabled = true;
  std::string frame_id = "lidar";
  std::string mode = "fast";
  std::vector<double> weights = {0.5, 0.5};
  std::vector<std::string> channels = {"x", "y"};

  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("rate_hz", rate_hz, "publish rate [Hz]").range(0.1, 1000.0);
    d.field("points", points, "points per cloud").range(1, 10000000);
    d.field("offset", offset, "index offset");
    d.field("big", big, "a large signed value");
    d.field("seed", seed, "random seed");
    d.field("enabled", enabled, "publish at all");
    d.field("frame_id", frame_id, "frame of the cloud").non_empty();
    d.field("mode", mode, "speed mode").one_of({"fast", "slow"});
    d.field("weights", weights, "mixing weights").range(0.0, 1.0).size(2);
    d.field("channels", channels, "channel names").non_empty();
  }
};

struct WindowParams {
  double min_m = 0.0;
  double max_m = 10.0;
  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("min_m", min_m, "near limit [m]").positive();
    d.field("max_m", max_m, "far limit [m]").positive();
  }
  std::string validate() const { return min_m < max_m ? "" : "min_m must be below max_m"; }
};

/// Fields in groups: "window.min_m" is min_m in the mapping under window.
struct GroupedParams {
  double gain = 1.0;
  double near_m = 0.5;
  double far_m = 10.0;
  uint32_t depth = 2;
  std::string validate() const {
    return near_m < far_m ? "" : "window.far_m = " + std::to_string(far_m) + " is not beyond near_m";
  }
  void declare(flisp::core::ParameterDeclaration& d) {
    d.field("gain", gain, "overall gain");
    d.field("window.near_m", near_m, "near limit [m]").positive();
    d.field("window.far_m", far_m, "far limit [m]").positive();
    d.field("window.history.depth", depth, "history depth").range(1, 10);
  }
};

const std::string kLabel = "component 'source' (demo/cloud_source)";

SourceParams read_source(const std::string& yaml) {
  const ParameterTree tree = ParameterTree::parse(yaml, "demo.yaml");
  return read_parameters<SourceParams>(&tree, kLabel);
}

/// The what() of the ConfigError thrown when reading `yaml`, or "" if none.
template <class P = SourceParams>
std::string error_of(const std::string& yaml) {
  const ParameterTree tree = ParameterTree::parse(yaml, "demo.yaml");
  try {
    read_parameters<P>(&tree, kLabel);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("parameters: defaults are kept when the tree is empty", "[parameters]") {
  const ParameterTree empty;
  const SourceParams params = read_parameters<SourceParams>(&empty, kLabel);
  CHECK(params.rate_hz == 10.0);
  CHECK(params.points == 1000u);
  CHECK(params.frame_id == "lidar");
  CHECK(params.weights == std::vector<double>{0.5, 0.5});
}

TEST_CASE("parameters: typed values are read", "[parameters]") {
  const SourceParams params = read_source(
      "rate_hz: 2.5\npoints: 64\noffset: -7\nbig: -9000000000\nseed: 18446744073709551615\n"
      "enabled: false\nframe_id: os_lidar\nmode: slow\nweights: [0.25, 1]\n"
      "channels: [range, intensity]\n");
  CHECK(params.rate_hz == 2.5);
  CHECK(params.points == 64u);
  CHECK(params.offset == -7);
  CHECK(params.big == -9000000000LL);
  CHECK(params.seed == std::numeric_limits<uint64_t>::max());
  CHECK_FALSE(params.enabled);
  CHECK(params.frame_id == "os_lidar");
  CHECK(params.mode == "slow");
  CHECK(params.weights == std::vector<double>{0.25, 1.0});
  CHECK(params.channels == std::vector<std::string>{"range", "intensity"});
}

TEST_CASE("parameters: a leading '+' and exponents are numbers", "[parameters]") {
  const SourceParams params = read_source("rate_hz: 1e2\npoints: +5\n");
  CHECK(params.rate_hz == 100.0);
  CHECK(params.points == 5u);
}

TEST_CASE("parameters: the error names file, line, column, component, field, value and rule",
          "[parameters]") {
  CHECK(error_of("points: 10\nrate_hz: -3\n") ==
        "demo.yaml:2:1: component 'source' (demo/cloud_source): parameter 'rate_hz' = -3: "
        "must be in [0.1, 1000]");
}

TEST_CASE("parameters: wrong types are rejected", "[parameters]") {
  CHECK_THAT(error_of("rate_hz: abc"),
             Catch::Contains("parameter 'rate_hz' = abc: expected a number"));
  CHECK_THAT(error_of("points: -3"),
             Catch::Contains("parameter 'points' = -3: expected an unsigned integer in "
                             "[0, 4294967295]"));
  CHECK_THAT(error_of("points: 4294967296"), Catch::Contains("expected an unsigned integer"));
  CHECK_THAT(error_of("points: 2.5"), Catch::Contains("parameter 'points' = 2.5"));
  CHECK_THAT(error_of("offset: 3000000000"),
             Catch::Contains("expected an integer in [-2147483648, 2147483647]"));
  CHECK_THAT(error_of("enabled: yes"),
             Catch::Contains("parameter 'enabled' = yes: expected true or false"));
  CHECK_THAT(error_of("rate_hz: [1, 2]"),
             Catch::Contains("parameter 'rate_hz' = [1, 2]: expected a value of type double"));
  CHECK_THAT(error_of("frame_id: {a: 1}"),
             Catch::Contains("parameter 'frame_id' = a mapping: expected a value of type string"));
  CHECK_THAT(error_of("rate_hz:"),
             Catch::Contains("parameter 'rate_hz' = null: expected a value of type double"));
  CHECK_THAT(error_of("weights: 0.5"),
             Catch::Contains("parameter 'weights' = 0.5: expected a value of type double[]"));
  CHECK_THAT(error_of("weights: [0.5, x]"),
             Catch::Contains("parameter 'weights' = [0.5, x]: element 1: expected a number"));
}

TEST_CASE("parameters: NaN and infinity are rejected", "[parameters]") {
  for (const char* text : {".nan", "nan", ".inf", "-.inf", "inf", "Infinity"}) {
    INFO(text);
    CHECK_THAT(error_of(std::string("rate_hz: ") + text),
               Catch::Contains("expected a finite number"));
  }
  CHECK_THAT(error_of("rate_hz: banana"), Catch::Contains("expected a number"));
  CHECK_THAT(error_of("rate_hz: 1e999"), Catch::Contains("out of the range of a double"));
}

TEST_CASE("parameters: constraints", "[parameters]") {
  CHECK_THAT(error_of("frame_id: ''"),
             Catch::Contains("parameter 'frame_id' = \"\": must not be empty"));
  CHECK_THAT(error_of("mode: turbo"),
             Catch::Contains("parameter 'mode' = \"turbo\": must be one of {fast, slow}"));
  CHECK_THAT(error_of("weights: [0.5, 2, 3]"),
             Catch::Contains("element 1 (2) must be in [0, 1] (and 1 more elements)"));
  CHECK_THAT(error_of("weights: [0.5]"), Catch::Contains("must have exactly 2 elements, not 1"));
  CHECK_THAT(error_of("channels: []"),
             Catch::Contains("parameter 'channels' = []: must not be empty"));
  CHECK_THAT(error_of<WindowParams>("min_m: 0"),
             Catch::Contains("parameter 'min_m' = 0: must be > 0"));
}

TEST_CASE("parameters: unknown keys list the known ones", "[parameters]") {
  CHECK(error_of<WindowParams>("min_m: 1\nmax: 4\n") ==
        "demo.yaml:2:1: component 'source' (demo/cloud_source): unknown parameter 'max' "
        "(known: min_m, max_m)");
}

TEST_CASE("parameters: dotted names read nested mappings", "[parameters]") {
  const ParameterTree tree =
      ParameterTree::parse("gain: 2\nwindow:\n  far_m: 20\n  history:\n    depth: 7\n", "g.yaml");
  const auto params = read_parameters<GroupedParams>(&tree, kLabel);
  CHECK(params.gain == 2.0);
  CHECK(params.near_m == 0.5);
  CHECK(params.far_m == 20.0);
  CHECK(params.depth == 7u);
  CHECK(tree.location("window.history.depth").line == 5);
  CHECK(tree.keys("window") == std::vector<std::string>{"far_m", "history"});
  CHECK(tree.keys("gain").empty());
  CHECK_FALSE(tree.has("window.depth"));
}

TEST_CASE("parameters: a dotted key is refused, not silently ignored", "[parameters]") {
  CHECK(error_of<GroupedParams>("window.far_m: 20\n") ==
        "demo.yaml:1:1: component 'source' (demo/cloud_source): parameter key 'window.far_m' "
        "contains '.': write the group as window: {far_m: ...}");
  CHECK_THAT(error_of<GroupedParams>("window:\n  history.depth: 7\n"),
             Catch::Contains("parameter key 'window.history.depth' contains '.': write the group "
                             "as history: {depth: ...}"));
}

TEST_CASE("parameters: problems inside groups name the full path and its line", "[parameters]") {
  CHECK(error_of<GroupedParams>("window:\n  near_m: -1\n") ==
        "demo.yaml:2:3: component 'source' (demo/cloud_source): parameter 'window.near_m' = -1: "
        "must be > 0");
  CHECK(error_of<GroupedParams>("window:\n  far: 3\n") ==
        "demo.yaml:2:3: component 'source' (demo/cloud_source): unknown parameter 'window.far' "
        "(known in window: near_m, far_m, history)");
  CHECK(error_of<GroupedParams>("windw:\n  far_m: 3\n") ==
        "demo.yaml:1:1: component 'source' (demo/cloud_source): unknown parameter 'windw' "
        "(known: gain, window)");
  CHECK(error_of<GroupedParams>("gain: 1\nwindow:\n  near_m: 4\n  far_m: 3\n") ==
        "demo.yaml:4:3: component 'source' (demo/cloud_source): window.far_m = 3.000000 is not "
        "beyond near_m");
  CHECK(error_of<GroupedParams>("window: 3\n") ==
        "demo.yaml:1:1: component 'source' (demo/cloud_source): parameter group 'window' must be "
        "a mapping of its parameters, not a scalar");
}

TEST_CASE("parameters: every problem is reported, one per line", "[parameters]") {
  const std::string text = error_of("rate_hz: 0\npoints: -3\nmode: turbo\nrate: 5\n");
  CHECK(text ==
        "demo.yaml:1:1: component 'source' (demo/cloud_source): parameter 'rate_hz' = 0: "
        "must be in [0.1, 1000]\n"
        "demo.yaml:2:1: component 'source' (demo/cloud_source): parameter 'points' = -3: "
        "expected an unsigned integer in [0, 4294967295]\n"
        "demo.yaml:3:1: component 'source' (demo/cloud_source): parameter 'mode' = \"turbo\": "
        "must be one of {fast, slow}\n"
        "demo.yaml:4:1: component 'source' (demo/cloud_source): unknown parameter 'rate' "
        "(known: rate_hz, points, offset, big, seed, enabled, frame_id, mode, weights, "
        "channels)");
}

TEST_CASE("parameters: the error's location is the first problem's", "[parameters]") {
  const ParameterTree tree = ParameterTree::parse("enabled: true\n  \nrate_hz: 0\n", "a.yaml");
  try {
    read_parameters<SourceParams>(&tree, kLabel);
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(e.where().file == "a.yaml");
    CHECK(e.where().line == 3);
    CHECK(e.where().column == 1);
    CHECK(e.message() == kLabel + ": parameter 'rate_hz' = 0: must be in [0.1, 1000]");
  }
}

TEST_CASE("parameters: validate() problems are reported with the others", "[parameters]") {
  const std::string text = error_of<WindowParams>("min_m: 5\nmax_m: 2\n");
  CHECK_THAT(text, Catch::Contains("component 'source' (demo/cloud_source): min_m must be below "
                                   "max_m"));
}

TEST_CASE("parameters: descriptions record type, default and constraint", "[parameters]") {
  const std::vector<ParameterDescription> descriptions = describe_parameters<SourceParams>();
  REQUIRE(descriptions.size() == 10);
  CHECK(descriptions[0].name == "rate_hz");
  CHECK(descriptions[0].type == "double");
  CHECK(descriptions[0].default_value == "10");
  CHECK(descriptions[0].description == "publish rate [Hz]");
  CHECK(descriptions[0].constraint == "in [0.1, 1000]");
  CHECK(descriptions[1].type == "uint32");
  CHECK(descriptions[1].constraint == "in [1, 10000000]");
  CHECK(descriptions[5].default_value == "true");
  CHECK(descriptions[6].default_value == "\"lidar\"");
  CHECK(descriptions[6].constraint == "non-empty");
  CHECK(descriptions[7].constraint == "one of {fast, slow}");
  CHECK(descriptions[8].type == "double[]");
  CHECK(descriptions[8].default_value == "[0.5, 0.5]");
  CHECK(descriptions[8].constraint == "in [0, 1], 2 elements");
  CHECK(descriptions[9].type == "string[]");
}

TEST_CASE("parameters: a constraint that does not fit the type is a programming error",
          "[parameters]") {
  struct Bad {
    std::string name = "x";
    void declare(flisp::core::ParameterDeclaration& d) { d.field("name", name, "").range(0, 1); }
  };
  CHECK_THROWS_AS(describe_parameters<Bad>(), std::logic_error);
}

TEST_CASE("parameter tree: locations are 1-based, duplicates and syntax errors rejected",
          "[parameters]") {
  const ParameterTree tree = ParameterTree::parse("a: 1\nlist: [x, y]\n", "t.yaml");
  CHECK(tree.keys() == std::vector<std::string>{"a", "list"});
  CHECK(tree.location("list").to_string() == "t.yaml:2:1");
  CHECK(tree.kind("list") == "sequence");
  CHECK(*tree.scalar("a") == "1");
  CHECK_FALSE(tree.scalar("list"));

  try {
    ParameterTree::parse("a: 1\nb: 2\na: 3\n", "t.yaml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()) == "t.yaml:3:1: duplicate key 'a'");
  }
  try {
    ParameterTree::parse("a: [1, 2\nb: 3\n", "t.yaml");
    FAIL("no error");
  } catch (const ConfigError& e) {
    CHECK(e.where().line == 2);
    CHECK_THAT(e.message(), Catch::StartsWith("YAML syntax error"));
  }
  CHECK_THROWS_AS(ParameterTree::parse("[1, 2]", "t.yaml"), ConfigError);
}
