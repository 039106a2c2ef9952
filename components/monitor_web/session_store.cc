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

void LoginThrottle::forget_outside_window(std::deque<double>& failures, double now) const {
  while (!failures.empty() && failures.front() <= now - window_s_) failures.pop_front();
}

bool LoginThrottle::allowed(const std::string& address, double now, double& retry_after_s) {
  const auto it = failures_.find(address);
  if (it == failures_.end()) return true;
  forget_outside_window(it->second, now);
  if (it->second.empty()) {
    failures_.erase(it);
    return true;
  }
  if (it->second.size() < max_failures_) return true;
  retry_after_s = it->second.front() + window_s_ - now;
  return false;
}

void LoginThrottle::make_room(double now) {
  for (auto it = failures_.begin(); it != failures_.end();) {
    forget_outside_window(it->second, now);
    it = it->second.empty() ? failures_.erase(it) : std::next(it);
  }
  if (failures_.size() < max_addresses_) return;
  auto quietest = failures_.begin();
  for (auto it = failures_.begin(); it != failures_.end(); ++it) {
    if (it->second.back() < quietest->second.back()) quietest = it;
  }
  failures_.erase(quietest);
}

void LoginThrottle::record_failure(const std::string& address, double now) {
  if (max_addresses_ == 0) return;
  if (failures_.find(address) == failures_.end() && failures_.size() >= max_addresses_) make_room(now);
  std::deque<double>& failures = failures_[address];
  failures.push_back(now);
  // Only the last max_failures_ matter to allowed().
  while (failures.size() > max_failures_ && max_failures_ > 0) failures.pop_front();
}

}  // namespace flisp::monitor_web
