#include "components/mavlink/mavlink_messages.h"

#include <stdexcept>
#include <string>

namespace flisp::mavlink {

namespace {

Payload blank(std::uint32_t id) { return Payload(message_info(id)->full_length, 0); }

// decode() takes the parser's padded payloads, or a caller's: anything shorter
// is padded here too, anything longer is refused.
Payload padded(std::uint32_t id, const Payload& payload) {
  const MessageInfo* info = message_info(id);
  if (payload.size() > info->full_length) {
    throw std::invalid_argument(std::string("MAVLink: ") + info->name + " payload of " +
                                std::to_string(payload.size()) + " bytes, the message has " +
                                std::to_string(info->full_length));
  }
  Payload p = payload;
  p.resize(info->full_length, 0);
  return p;
}

void put_target(Payload& p, const PositionTargetFields& t) {
  put_u32(p, 0, t.time_boot_ms);
  const float values[] = {t.x, t.y, t.z, t.vx, t.vy, t.vz, t.afx, t.afy, t.afz, t.yaw, t.yaw_rate};
  for (std::size_t i = 0; i < 11; ++i) put_f32(p, 4 + 4 * i, values[i]);
  put_u16(p, 48, t.type_mask);
}

void get_target(const Payload& p, PositionTargetFields& t) {
  t.time_boot_ms = get_u32(p, 0);
  float* values[] = {&t.x, &t.y, &t.z, &t.vx, &t.vy, &t.vz, &t.afx, &t.afy, &t.afz, &t.yaw, &t.yaw_rate};
  for (std::size_t i = 0; i < 11; ++i) *values[i] = get_f32(p, 4 + 4 * i);
  t.type_mask = get_u16(p, 48);
}

}  // namespace

Payload Heartbeat::encode() const {
  Payload p = blank(kId);
  put_u32(p, 0, custom_mode);
  put_u8(p, 4, type);
  put_u8(p, 5, autopilot);
  put_u8(p, 6, base_mode);
  put_u8(p, 7, system_status);
  put_u8(p, 8, mavlink_version);
  return p;
}

Heartbeat Heartbeat::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  Heartbeat m;
  m.custom_mode = get_u32(p, 0);
  m.type = get_u8(p, 4);
  m.autopilot = get_u8(p, 5);
  m.base_mode = get_u8(p, 6);
  m.system_status = get_u8(p, 7);
  m.mavlink_version = get_u8(p, 8);
  return m;
}

Payload Attitude::encode() const {
  Payload p = blank(kId);
  put_u32(p, 0, time_boot_ms);
  const float values[] = {roll, pitch, yaw, rollspeed, pitchspeed, yawspeed};
  for (std::size_t i = 0; i < 6; ++i) put_f32(p, 4 + 4 * i, values[i]);
  return p;
}

Attitude Attitude::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  Attitude m;
  m.time_boot_ms = get_u32(p, 0);
  float* values[] = {&m.roll, &m.pitch, &m.yaw, &m.rollspeed, &m.pitchspeed, &m.yawspeed};
  for (std::size_t i = 0; i < 6; ++i) *values[i] = get_f32(p, 4 + 4 * i);
  return m;
}

Payload LocalPositionNed::encode() const {
  Payload p = blank(kId);
  put_u32(p, 0, time_boot_ms);
  const float values[] = {x, y, z, vx, vy, vz};
  for (std::size_t i = 0; i < 6; ++i) put_f32(p, 4 + 4 * i, values[i]);
  return p;
}

LocalPositionNed LocalPositionNed::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  LocalPositionNed m;
  m.time_boot_ms = get_u32(p, 0);
  float* values[] = {&m.x, &m.y, &m.z, &m.vx, &m.vy, &m.vz};
  for (std::size_t i = 0; i < 6; ++i) *values[i] = get_f32(p, 4 + 4 * i);
  return m;
}

Payload CommandLong::encode() const {
  Payload p = blank(kId);
  const float values[] = {param1, param2, param3, param4, param5, param6, param7};
  for (std::size_t i = 0; i < 7; ++i) put_f32(p, 4 * i, values[i]);
  put_u16(p, 28, command);
  put_u8(p, 30, target_system);
  put_u8(p, 31, target_component);
  put_u8(p, 32, confirmation);
  return p;
}

CommandLong CommandLong::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  CommandLong m;
  float* values[] = {&m.param1, &m.param2, &m.param3, &m.param4, &m.param5, &m.param6, &m.param7};
  for (std::size_t i = 0; i < 7; ++i) *values[i] = get_f32(p, 4 * i);
  m.command = get_u16(p, 28);
  m.target_system = get_u8(p, 30);
  m.target_component = get_u8(p, 31);
  m.confirmation = get_u8(p, 32);
  return m;
}

Payload CommandAck::encode() const {
  Payload p = blank(kId);
  put_u16(p, 0, command);
  put_u8(p, 2, result);
  put_u8(p, 3, progress);
  put_i32(p, 4, result_param2);
  put_u8(p, 8, target_system);
  put_u8(p, 9, target_component);
  return p;
}

CommandAck CommandAck::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  CommandAck m;
  m.command = get_u16(p, 0);
  m.result = get_u8(p, 2);
  m.progress = get_u8(p, 3);
  m.result_param2 = get_i32(p, 4);
  m.target_system = get_u8(p, 8);
  m.target_component = get_u8(p, 9);
  return m;
}

Payload SetPositionTargetLocalNed::encode() const {
  Payload p = blank(kId);
  put_target(p, *this);
  put_u8(p, 50, target_system);
  put_u8(p, 51, target_component);
  put_u8(p, 52, coordinate_frame);
  return p;
}

SetPositionTargetLocalNed SetPositionTargetLocalNed::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  SetPositionTargetLocalNed m;
  get_target(p, m);
  m.target_system = get_u8(p, 50);
  m.target_component = get_u8(p, 51);
  m.coordinate_frame = get_u8(p, 52);
  return m;
}

Payload PositionTargetLocalNed::encode() const {
  Payload p = blank(kId);
  put_target(p, *this);
  put_u8(p, 50, coordinate_frame);
  return p;
}

PositionTargetLocalNed PositionTargetLocalNed::decode(const Payload& payload) {
  const Payload p = padded(kId, payload);
  PositionTargetLocalNed m;
  get_target(p, m);
  m.coordinate_frame = get_u8(p, 50);
  return m;
}

}  // namespace flisp::mavlink
