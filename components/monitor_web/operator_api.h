// The login and the operator commands of the monitor's page, as HTTP routes
// (docs/components/monitor_web.md):
//   POST /api/login   {"user": "...", "password": "..."} -> session cookie
//   POST /api/logout
//   GET  /api/session -> {"user": "..."} or 401
//   POST /api/command {"action": "hold|resume|arm|disarm|pause|resume_mission",
//                      "reason": "..."} -> 401 without a live session
// The cookie is HttpOnly and SameSite=Strict; POST bodies must be
// application/json, which a cross-site form cannot send. The routes run on the
// web server's event-loop thread only.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "components/monitor_web/http_request.h"
#include "components/monitor_web/http_response.h"
#include "components/monitor_web/password_hash.h"
#include "components/monitor_web/session_store.h"

namespace flisp::monitor_web {

/// What an operator asked for, in the terms of flisp::msg::OperatorCommand.
struct OperatorOrder {
  enum class Verb { kArm, kDisarm, kHold, kResume };
  Verb verb = Verb::kHold;
  std::string target;  ///< "uav", or "" for every receiver (the mission's pause and resume)
  std::string action;  ///< as asked, e.g. "pause"
  std::string user;
  std::string reason;
};

struct OperatorApiOptions {
  PasswordHash password;
  double session_s = 1800;
  std::size_t max_failed_logins = 5;
  double failed_login_window_s = 60;
};

class OperatorApi {
 public:
  using Clock = std::function<double()>;  ///< monotonic seconds
  using Sink = std::function<void(const OperatorOrder&)>;

  /// `sink` is called for each accepted command; a std::exception it throws
  /// makes the command's response a 500 naming it.
  OperatorApi(OperatorApiOptions options, Sink sink, Clock clock = steady_seconds);

  HttpResponse login(const HttpRequest& request);
  HttpResponse logout(const HttpRequest& request);
  HttpResponse session(const HttpRequest& request);
  HttpResponse command(const HttpRequest& request);

  static double steady_seconds();
  static constexpr const char* kCookie = "flisp_session";

 private:
  // The user of the request's live session, or nullptr.
  const std::string* session_user(const HttpRequest& request);

  OperatorApiOptions options_;
  Sink sink_;
  Clock clock_;
  SessionStore sessions_;
  LoginThrottle throttle_;
};

/// The value of cookie `name` in the request's Cookie header fields, "" if none.
std::string cookie_value(const HttpRequest& request, const std::string& name);

}  // namespace flisp::monitor_web
