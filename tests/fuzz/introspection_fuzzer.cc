// libFuzzer target for flisp_introspection (clang only; see
// core/introspection/CMakeLists.txt). Input byte 0 picks the mode:
//   even: the rest is CDR, decoded as the struct picked by byte 1 of kIdl;
//   odd:  the rest is IDL text; when it parses, each struct decodes a fixed blob.
// Either way the only acceptable failures are DecodeError and IdlError.
//   cmake --build <clang build dir> --target introspection_fuzzer
//   ./introspection_fuzzer -max_total_time=60
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/introspection/cdr_decoder.h"
#include "core/introspection/idl_parser.h"
#include "core/introspection/value_render.h"

namespace fi = flisp::introspection;

namespace {

// Every feature the decoder handles, in a few structs.
constexpr std::string_view kIdl = R"(
module fuzz {
  enum Mode { OFF, @value(5) ON, AUTO };
  typedef double Matrix[2][3];
  struct Base { octet id; int64 stamp; };
  struct Item : Base { string<16> name; Mode mode; boolean flag; char c; wchar w; };
  struct Node;
  struct Node { wstring label; sequence<Node, 4> children; };
  struct Everything {
    int8 a; uint16 b; int32 c; uint64 d; float e; double f;
    Matrix m; sequence<Item> items; sequence<sequence<octet>> blobs; Node tree;
    sequence<string, 8> names; uint8 raw[3];
  };
};
)";

const fi::TypeTable& types() {
  static const fi::TypeTable table = fi::parse_idl(kIdl, "fuzz.idl");
  return table;
}

void decode(const fi::TypeTable& table, const std::string& name, const std::uint8_t* data, std::size_t size) {
  try {
    const fi::Value value = fi::decode_cdr(table, name, data, size);
    fi::to_yaml(value);
    fi::to_json(value, fi::RenderOptions{0, false});
  } catch (const fi::DecodeError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  if (data[0] % 2 == 0) {
    const std::vector<std::string> names = types().struct_names();
    decode(types(), names[data[1] % names.size()], data + 2, size - 2);
    return 0;
  }
  try {
    const fi::TypeTable table =
        fi::parse_idl(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1));
    static const std::vector<std::uint8_t> kBlob = {0x00, 0x01, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00,
                                                    0x01, 0x00, 0x00, 0x00, 0x41, 0x00, 0x00, 0x00};
    for (const std::string& name : table.struct_names()) decode(table, name, kBlob.data(), kBlob.size());
  } catch (const fi::IdlError&) {
  }
  return 0;
}
