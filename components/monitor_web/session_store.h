// The monitor's login sessions: random 128-bit ids (OpenSSL RAND_bytes, as 32
// hex digits) that expire a fixed time after the login, and a limit on failed
// logins per client address (after `max_failures` from one address within
// `window_s`, that address's logins are refused until the window has passed,
// whatever the password; other addresses are not affected). Times are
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
  /// At most `max_addresses` addresses are tracked: a failure from a new one
  /// when the table is full first forgets the addresses with no failure left in
  /// the window, then, if none, the address whose latest failure is oldest (so
  /// a flood from many addresses costs bounded memory and can only make the
  /// limit forget a quiet address early, never lock anyone out).
  LoginThrottle(std::size_t max_failures, double window_s, std::size_t max_addresses = 1024)
      : max_failures_(max_failures), window_s_(window_s), max_addresses_(max_addresses) {}
  /// Whether a login attempt from `address` may be checked now; when not,
  /// `retry_after_s` says when.
  bool allowed(const std::string& address, double now, double& retry_after_s);
  void record_failure(const std::string& address, double now);
  std::size_t addresses() const { return failures_.size(); }

 private:
  void forget_outside_window(std::deque<double>& failures, double now) const;
  void make_room(double now);

  std::size_t max_failures_;
  double window_s_;
  std::size_t max_addresses_;
  std::map<std::string, std::deque<double>> failures_;  // by address, oldest first
};

}  // namespace flisp::monitor_web
