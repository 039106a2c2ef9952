#include "components/monitor_web/session_store.h"

#include <openssl/rand.h>

#include <stdexcept>

namespace flisp::monitor_web {

std::string SessionStore::create(const std::string& user, double now) {
  // Expired sessions are forgotten here too, so the table stays as small as
  // the logins of one lifetime.
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    it = it->second.expires <= now ? sessions_.erase(it) : std::next(it);
  }
  unsigned char bytes[16];
  if (RAND_bytes(bytes, sizeof bytes) != 1) throw std::runtime_error("RAND_bytes failed (OpenSSL)");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string id;
  for (const unsigned char b : bytes) {
    id += kHex[b >> 4];
    id += kHex[b & 15];
  }
  sessions_[id] = Session{user, now + lifetime_s_};
  return id;
}

const std::string* SessionStore::user_of(const std::string& id, double now) {
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return nullptr;
  if (it->second.expires <= now) {
    sessions_.erase(it);
    return nullptr;
  }
  return &it->second.user;
}

bool LoginThrottle::allowed(double now, double& retry_after_s) {
  while (!failures_.empty() && failures_.front() <= now - window_s_) failures_.pop_front();
  if (failures_.size() < max_failures_) return true;
  retry_after_s = failures_.front() + window_s_ - now;
  return false;
}

}  // namespace flisp::monitor_web
