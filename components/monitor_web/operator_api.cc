#include "components/monitor_web/operator_api.h"

#include <chrono>
#include <strings.h>

#include <cctype>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "components/monitor_web/json_text.h"
#include "core/json_reader.h"

namespace flisp::monitor_web {
namespace {

HttpResponse reply(int status, const std::string& json) {
  HttpResponse r;
  r.status = status;
  r.content_type = "application/json";
  r.body = json;
  return r;
}

HttpResponse error(int status, const std::string& message) {
  return reply(status, "{\"error\":" + json_quote(message) + "}");
}

bool is_json(const HttpRequest& request) {
  const std::string* type = request.header("Content-Type");
  return type != nullptr && type->rfind("application/json", 0) == 0;
}

// A string member of a JSON object body, "" when absent; throws naming a
// member that is not a string.
std::string string_member(const core::JsonNode& body, const std::string& key) {
  const auto it = body.members.find(key);
  if (it == body.members.end()) return "";
  if (it->second.kind != core::JsonNode::Kind::kString) throw std::runtime_error("'" + key + "' is not a string");
  return it->second.text;
}

bool valid_user(const std::string& user) {
  if (user.empty() || user.size() > 32) return false;
  for (const char c : user) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  }
  return true;
}

struct ActionEntry {
  const char* action;
  OperatorOrder::Verb verb;
  const char* target;
};
constexpr ActionEntry kActions[] = {
    {"hold", OperatorOrder::Verb::kHold, "uav"},     {"resume", OperatorOrder::Verb::kResume, "uav"},
    {"arm", OperatorOrder::Verb::kArm, "uav"},       {"disarm", OperatorOrder::Verb::kDisarm, "uav"},
    {"pause", OperatorOrder::Verb::kHold, ""},       {"resume_mission", OperatorOrder::Verb::kResume, ""},
};

}  // namespace

std::string cookie_value(const HttpRequest& request, const std::string& name) {
  for (const auto& [field, value] : request.headers) {
    if (field.size() != 6 || strncasecmp(field.c_str(), "cookie", 6) != 0) continue;
    std::size_t start = 0;
    while (start < value.size()) {
      std::size_t end = value.find(';', start);
      if (end == std::string::npos) end = value.size();
      std::string pair = value.substr(start, end - start);
      const std::size_t first = pair.find_first_not_of(' ');
      pair = first == std::string::npos ? "" : pair.substr(first);
      if (pair.rfind(name + "=", 0) == 0) return pair.substr(name.size() + 1);
      start = end + 1;
    }
  }
  return "";
}

double OperatorApi::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

OperatorApi::OperatorApi(OperatorApiOptions options, Sink sink, Clock clock)
    : options_(std::move(options)),
      sink_(std::move(sink)),
      clock_(std::move(clock)),
      sessions_(options_.session_s),
      throttle_(options_.max_failed_logins, options_.failed_login_window_s) {}

const std::string* OperatorApi::session_user(const HttpRequest& request) {
  const std::string id = cookie_value(request, kCookie);
  return id.empty() ? nullptr : sessions_.user_of(id, clock_());
}

HttpResponse OperatorApi::login(const HttpRequest& request) {
  if (!is_json(request)) return error(415, "login: the body must be application/json");
  const double now = clock_();
  double retry_after = 0;
  if (!throttle_.allowed(request.peer, now, retry_after)) {
    HttpResponse r = error(429, "too many failed logins; try again later");
    r.headers.emplace_back("Retry-After", std::to_string(static_cast<int>(std::ceil(retry_after))));
    return r;
  }
  std::string user, password;
  try {
    const core::JsonNode body = core::parse_json(request.body);
    user = string_member(body, "user");
    password = string_member(body, "password");
  } catch (const std::runtime_error& e) {
    return error(400, std::string("login: ") + e.what());
  }
  if (!valid_user(user)) return error(400, "login: 'user' must be 1-32 letters, digits, '_', '-' or '.'");
  if (!verify_password(options_.password, password)) {
    throttle_.record_failure(request.peer, now);
    return error(401, "wrong password");
  }
  const std::string id = sessions_.create(user, now);
  HttpResponse r = reply(200, "{\"user\":" + json_quote(user) + ",\"expires_in_s\":" + json_number(options_.session_s) + "}");
  r.headers.emplace_back("Set-Cookie", std::string(kCookie) + "=" + id + "; Path=/; HttpOnly; SameSite=Strict; Max-Age=" +
                                           std::to_string(static_cast<long>(options_.session_s)));
  return r;
}

HttpResponse OperatorApi::logout(const HttpRequest& request) {
  sessions_.remove(cookie_value(request, kCookie));
  HttpResponse r = reply(200, "{}");
  r.headers.emplace_back("Set-Cookie", std::string(kCookie) + "=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0");
  return r;
}

HttpResponse OperatorApi::session(const HttpRequest& request) {
  const std::string* user = session_user(request);
  if (user == nullptr) return error(401, "not logged in");
  return reply(200, "{\"user\":" + json_quote(*user) + "}");
}

HttpResponse OperatorApi::command(const HttpRequest& request) {
  const std::string* user = session_user(request);
  if (user == nullptr) return error(401, "not logged in (or the session expired): commands need a login");
  if (!is_json(request)) return error(415, "command: the body must be application/json");
  OperatorOrder order;
  try {
    const core::JsonNode body = core::parse_json(request.body);
    order.action = string_member(body, "action");
    order.reason = string_member(body, "reason");
  } catch (const std::runtime_error& e) {
    return error(400, std::string("command: ") + e.what());
  }
  const ActionEntry* entry = nullptr;
  for (const ActionEntry& e : kActions) {
    if (order.action == e.action) entry = &e;
  }
  if (entry == nullptr) {
    return error(400, "command: unknown action '" + order.action + "' (hold, resume, arm, disarm, pause, resume_mission)");
  }
  order.verb = entry->verb;
  order.target = entry->target;
  order.user = *user;
  if (order.reason.empty()) order.reason = "operator " + order.action + " from the monitor";
  try {
    sink_(order);
  } catch (const std::exception& e) {
    return error(500, std::string("command not sent: ") + e.what());
  }
  return reply(200, "{\"sent\":" + json_quote(order.action) + ",\"target\":" + json_quote(order.target) + "}");
}

}  // namespace flisp::monitor_web
