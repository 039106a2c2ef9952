// The monitor's login sessions: random 128-bit ids (OpenSSL RAND_bytes, as 32
// hex digits) that expire a fixed time after the login, and a limit on failed
// logins (after `max_failures` within `failure_window_s`, every login is
// refused until the window has passed, whatever the password). Times are
// seconds of a monotonic clock given by the caller. Not thread-safe: the web
// server's event-loop thread is its only user.
#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <string>

namespace flisp::monitor_web {

class SessionStore {
 public:
  explicit SessionStore(double lifetime_s) : lifetime_s_(lifetime_s) {}
  /// A new session for `user`; returns its id.
  std::string create(const std::string& user, double now);
  /// The user of a live session, or nullptr (unknown or expired: then forgotten).
  const std::string* user_of(const std::string& id, double now);
  void remove(const std::string& id) { sessions_.erase(id); }
  std::size_t size() const { return sessions_.size(); }
  double lifetime_s() const { return lifetime_s_; }

 private:
  struct Session {
    std::string user;
    double expires;
  };
  double lifetime_s_;
  std::map<std::string, Session> sessions_;
};

class LoginThrottle {
 public:
  LoginThrottle(std::size_t max_failures, double window_s) : max_failures_(max_failures), window_s_(window_s) {}
  /// Whether a login attempt may be checked now; when not, `retry_after_s` says when.
  bool allowed(double now, double& retry_after_s);
  void record_failure(double now) { failures_.push_back(now); }

 private:
  std::size_t max_failures_;
  double window_s_;
  std::deque<double> failures_;
};

}  // namespace flisp::monitor_web
