#include "components/monitor_web/password_hash.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>

#include <stdexcept>
#include <vector>

#include "components/monitor_web/base64.h"

namespace flisp::monitor_web {
namespace {

constexpr const char* kScheme = "pbkdf2-sha256";

std::string derive(const std::string& password, const std::string& salt, uint32_t iterations, std::size_t length) {
  std::string key(length, '\0');
  if (PKCS5_PBKDF2_HMAC(password.data(), static_cast<int>(password.size()),
                        reinterpret_cast<const unsigned char*>(salt.data()), static_cast<int>(salt.size()),
                        static_cast<int>(iterations), EVP_sha256(), static_cast<int>(length),
                        reinterpret_cast<unsigned char*>(key.data())) != 1) {
    throw std::runtime_error("PBKDF2-HMAC-SHA256 failed (OpenSSL)");
  }
  return key;
}

std::string decode_part(const std::string& text, const char* what) {
  std::string bytes;
  if (text.empty() || !base64_decode(text, bytes)) {
    throw std::invalid_argument(std::string("password hash: the ") + what + " is not base64");
  }
  return bytes;
}

}  // namespace

PasswordHash parse_password_hash(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dollar = text.find('$', start);
    parts.push_back(text.substr(start, dollar == std::string::npos ? std::string::npos : dollar - start));
    if (dollar == std::string::npos) break;
    start = dollar + 1;
  }
  if (parts.size() != 4 || parts[0] != kScheme) {
    throw std::invalid_argument("password hash: expected pbkdf2-sha256$<iterations>$<salt base64>$<key base64>");
  }
  PasswordHash hash;
  if (parts[1].empty() || parts[1].size() > 9 || parts[1].find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("password hash: iterations '" + parts[1] + "' is not a number up to 999999999");
  }
  hash.iterations = static_cast<uint32_t>(std::stoul(parts[1]));
  if (hash.iterations < 1000) throw std::invalid_argument("password hash: fewer than 1000 iterations");
  hash.salt = decode_part(parts[2], "salt");
  hash.key = decode_part(parts[3], "derived key");
  if (hash.salt.size() < 8) throw std::invalid_argument("password hash: the salt is shorter than 8 bytes");
  if (hash.key.size() < 16) throw std::invalid_argument("password hash: the derived key is shorter than 16 bytes");
  return hash;
}

std::string make_password_hash(const std::string& password, uint32_t iterations) {
  std::string salt(16, '\0');
  if (RAND_bytes(reinterpret_cast<unsigned char*>(salt.data()), static_cast<int>(salt.size())) != 1) {
    throw std::runtime_error("RAND_bytes failed (OpenSSL)");
  }
  return std::string(kScheme) + "$" + std::to_string(iterations) + "$" + base64_encode(salt) + "$" +
         base64_encode(derive(password, salt, iterations, 32));
}

bool verify_password(const PasswordHash& hash, const std::string& password) {
  const std::string key = derive(password, hash.salt, hash.iterations, hash.key.size());
  return CRYPTO_memcmp(key.data(), hash.key.data(), key.size()) == 0;
}

}  // namespace flisp::monitor_web
