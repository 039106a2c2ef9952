// Seeded mutation fuzzing of decode_cdr and parse_idl: on any input they must
// return a result or throw their own error type, never crash, hang or throw
// anything else. Run once under -fsanitize=address,undefined as well.
#include <catch2/catch.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>
#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/introspection/cdr_decoder.h"
#include "core/introspection/idl_parser.h"
#include "core/introspection/value_render.h"
#include "core/type_info.h"
#include "flisp/msg/healthPubSubTypes.h"
#include "flisp/msg/imagePubSubTypes.h"
#include "flisp/msg/imuPubSubTypes.h"
#include "flisp/msg/pathPubSubTypes.h"
#include "flisp/msg/planner_statusPubSubTypes.h"
#include "flisp/msg/point_cloudPubSubTypes.h"

namespace fi = flisp::introspection;
namespace msg = flisp::msg;
using Bytes = std::vector<std::uint8_t>;

namespace {

constexpr std::uint64_t kSeed = 20240611;

/// One real message: its bytes and the types to decode it with.
struct Corpus {
  std::string type_name;
  std::shared_ptr<const fi::TypeTable> types;
  Bytes bytes;
};

template <class PubSubType, class Msg>
Corpus make_corpus(Msg& message) {
  const flisp::core::TypeInfo& info = flisp::core::type_info<Msg>();
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&message)());
  REQUIRE(type.serialize(&message, &payload));
  return {info.idl_name, std::make_shared<const fi::TypeTable>(fi::parse_idl(info.idl_text, info.idl_name)),
          Bytes(payload.data, payload.data + payload.length)};
}

void fill_header(msg::Header& header, const std::string& frame_id) {
  header.stamp().sec(1700000000);
  header.stamp().nanosec(123456789);
  header.frame_id(frame_id);
  header.seq(77);
}

std::vector<Corpus> make_corpora() {
  std::vector<Corpus> corpora;
  msg::PointCloud cloud;
  fill_header(cloud.header(), "os_lidar");
  for (const char* name : {"x", "y", "z", "intensity"}) {
    msg::PointField field;
    field.name(name);
    field.datatype(msg::POINT_FIELD_FLOAT32);
    field.count(1);
    cloud.fields().push_back(field);
  }
  cloud.data().assign(64, 0x5a);
  cloud.is_dense(true);
  corpora.push_back(make_corpus<msg::PointCloudPubSubType>(cloud));

  msg::Path path;
  fill_header(path.header(), "odom");
  for (int i = 0; i < 3; ++i) {
    msg::PoseStamped pose;
    fill_header(pose.header(), "pose" + std::to_string(i));
    pose.pose().position().x(i);
    path.poses().push_back(pose);
  }
  path.status(msg::PATH_BLOCKED);
  path.reason("obstacle");
  corpora.push_back(make_corpus<msg::PathPubSubType>(path));

  msg::ComponentHealth health;
  fill_header(health.header(), "");
  health.host("ugv");
  health.state(msg::COMPONENT_RUNNING);
  health.ports().resize(2);
  health.ports()[0].port("cloud");
  health.ports()[1].direction(msg::PORT_OUTPUT);
  corpora.push_back(make_corpus<msg::ComponentHealthPubSubType>(health));

  msg::Imu imu;
  fill_header(imu.header(), "imu");
  imu.orientation().w(1.0);
  imu.orientation_covariance()[0] = -1.0;
  corpora.push_back(make_corpus<msg::ImuPubSubType>(imu));

  msg::PlannerStatus status;
  fill_header(status.header(), "base_link");
  status.planner("flisp");
  status.stages().resize(3);
  status.stages()[1].stage("binning");
  corpora.push_back(make_corpus<msg::PlannerStatusPubSubType>(status));

  msg::Image image;
  fill_header(image.header(), "camera");
  image.encoding("mono8");
  image.data().assign(40, 0x11);
  corpora.push_back(make_corpus<msg::ImagePubSubType>(image));
  return corpora;
}

/// A u32 likely to be an interesting length or count.
std::uint32_t interesting_u32(std::mt19937_64& rng, std::size_t size) {
  switch (rng() % 8) {
    case 0: return 0;
    case 1: return 1;
    case 2: return 0xffffffffu;
    case 3: return 0x80000000u;
    case 4: return static_cast<std::uint32_t>(size);
    case 5: return static_cast<std::uint32_t>(size + 1 + rng() % 16);
    case 6: return static_cast<std::uint32_t>(rng() % 64);
    default: return static_cast<std::uint32_t>(rng());
  }
}

void mutate(Bytes& bytes, std::mt19937_64& rng) {
  const int mutations = 1 + static_cast<int>(rng() % 4);
  for (int m = 0; m < mutations; ++m) {
    const std::size_t size = bytes.size();
    switch (rng() % 7) {
      case 0:  // bit flip
        if (size != 0) bytes[rng() % size] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        break;
      case 1:  // random byte
        if (size != 0) bytes[rng() % size] = static_cast<std::uint8_t>(rng());
        break;
      case 2:  // a random length at an aligned offset, little or big endian
        if (size >= 8) {
          const std::size_t offset = 4 + 4 * (rng() % ((size - 4) / 4));
          const std::uint32_t value = interesting_u32(rng, size);
          const bool big = rng() % 4 == 0;
          for (int i = 0; i < 4 && offset + i < size; ++i) {
            bytes[offset + i] = static_cast<std::uint8_t>(value >> (8 * (big ? 3 - i : i)));
          }
        }
        break;
      case 3:  // truncate
        bytes.resize(size == 0 ? 0 : rng() % size);
        break;
      case 4: {  // insert random bytes (one rng() per statement: argument order is unspecified)
        const std::size_t at = size == 0 ? 0 : rng() % size;
        const std::size_t count = 1 + rng() % 8;
        bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at), count, static_cast<std::uint8_t>(rng()));
        break;
      }
      case 5:  // erase a range
        if (size != 0) {
          const std::size_t start = rng() % size;
          bytes.erase(bytes.begin() + static_cast<std::ptrdiff_t>(start),
                      bytes.begin() + static_cast<std::ptrdiff_t>(std::min(size, start + 1 + rng() % 8)));
        }
        break;
      default:  // encapsulation header
        if (size >= 2) bytes[1] = static_cast<std::uint8_t>(rng() % 3);
        break;
    }
  }
}

enum class Outcome { kValue, kDecodeError };

/// Decodes and renders; anything thrown but DecodeError fails the test.
Outcome decode_and_render(const fi::TypeTable& types, const std::string& type_name, const Bytes& bytes,
                          bool render) {
  try {
    const fi::Value value = fi::decode_cdr(types, type_name, bytes.data(), bytes.size());
    if (render) {
      const std::string yaml = fi::to_yaml(value);
      const std::string json = fi::to_json(value, fi::RenderOptions{0, false});
      REQUIRE_FALSE(yaml.empty());
      REQUIRE_FALSE(json.empty());
    }
    return Outcome::kValue;
  } catch (const fi::DecodeError&) {
    return Outcome::kDecodeError;
  }
}

}  // namespace

TEST_CASE("mutated real messages decode or throw DecodeError", "[introspection][fuzz]") {
  const std::vector<Corpus> corpora = make_corpora();
  std::mt19937_64 rng(kSeed);
  std::size_t values = 0;
  std::size_t errors = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int iteration = 0; iteration < 100000; ++iteration) {
    const Corpus& corpus = corpora[rng() % corpora.size()];
    Bytes bytes = corpus.bytes;
    mutate(bytes, rng);
    const Outcome outcome = decode_and_render(*corpus.types, corpus.type_name, bytes, iteration % 8 == 0);
    (outcome == Outcome::kValue ? values : errors) += 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(values << " decoded, " << errors << " rejected in " << seconds << " s");
  CHECK(values > 1000);
  CHECK(errors > 1000);
  CHECK(values + errors == 100000);
}

TEST_CASE("mutated IDL parses or throws IdlError, and its types decode random bytes",
          "[introspection][fuzz]") {
  std::vector<std::string> texts;
  for (const flisp::core::TypeInfo& info : flisp::core::registered_types()) texts.emplace_back(info.idl_text);
  REQUIRE_FALSE(texts.empty());
  static const char* const kTokens[] = {
      "{",        "}",     ";",     "<",          ">",       ">>",         "::",         "@key ",    "[",
      "]",        "[0]",   "[4]",   "struct ",    "module ", "sequence<",  ",",          "(",        ")",
      "-",        "0x",    "1",     "4294967296", "//",      "/*",         "\"",         "'",        "#",
      "typedef ", "long ", "enum ", "const ",     "string<", "@optional ", "struct N; ", "unsigned "};
  std::mt19937_64 rng(kSeed + 1);
  std::size_t parsed = 0;
  std::size_t rejected = 0;
  for (int iteration = 0; iteration < 20000; ++iteration) {
    std::string text = texts[rng() % texts.size()];
    const int mutations = 1 + static_cast<int>(rng() % 3);
    for (int m = 0; m < mutations; ++m) {
      const std::size_t pos = rng() % (text.size() + 1);
      switch (rng() % 3) {
        case 0: text.insert(pos, kTokens[rng() % (sizeof kTokens / sizeof kTokens[0])]); break;
        case 1: text.erase(pos, 1 + rng() % 12); break;
        default:
          if (pos < text.size()) text[pos] = static_cast<char>(rng());
          break;
      }
    }
    std::unique_ptr<fi::TypeTable> types;
    try {
      types = std::make_unique<fi::TypeTable>(fi::parse_idl(text));
    } catch (const fi::IdlError&) {
      ++rejected;
      continue;
    }
    ++parsed;
    for (const std::string& name : types->struct_names()) {
      Bytes bytes(rng() % 200);
      for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : 0);
      if (bytes.size() >= 2) bytes[0] = 0, bytes[1] = 1;
      decode_and_render(*types, name, bytes, true);
    }
  }
  INFO(parsed << " parsed, " << rejected << " rejected");
  CHECK(parsed > 100);
  CHECK(rejected > 100);
}
