// Salted password hashes for the monitor's login: PBKDF2-HMAC-SHA256
// (OpenSSL libcrypto), written as
//   pbkdf2-sha256$<iterations>$<salt, base64>$<derived key, base64>
// (docs/components/monitor_web.md shows how to make one with python3 or the
// `make_password_hash` function used by the tests).
#pragma once

#include <cstdint>
#include <string>

namespace flisp::monitor_web {

struct PasswordHash {
  uint32_t iterations = 0;
  std::string salt;  ///< raw bytes
  std::string key;   ///< raw bytes of the derived key (its length is the one derived)
};

/// Parses the text form; std::invalid_argument naming the part that is wrong.
PasswordHash parse_password_hash(const std::string& text);
/// The text form of a new hash of `password` with a random 16-byte salt.
std::string make_password_hash(const std::string& password, uint32_t iterations = 100000);
/// Whether `password` derives the same key (compared in constant time).
bool verify_password(const PasswordHash& hash, const std::string& password);

}  // namespace flisp::monitor_web
