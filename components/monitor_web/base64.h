// Base64 (RFC 4648, with padding): the WebSocket accept key and the schema of
// Foxglove channels (a FileDescriptorSet) travel as base64 text, and so do the
// salt and key of the login's password hash.
#pragma once

#include <string>
#include <string_view>

namespace flisp::monitor_web {

std::string base64_encode(std::string_view bytes);
/// Decodes padded or unpadded base64 into `bytes`; false when `text` holds
/// anything else (other characters, a bad length, bits after the padding).
bool base64_decode(std::string_view text, std::string& bytes);

}  // namespace flisp::monitor_web
