#include "tests/mavlink/mavlink_fields.h"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "components/mavlink/mavlink_messages.h"
#include "components/mavlink/mavlink_px4.h"

namespace flisp::mavlink::test {

namespace {

std::string bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  char text[16];
  std::snprintf(text, sizeof text, "0x%08x", b);
  return text;
}

std::string num(long long v) { return std::to_string(v); }

void put_target(Fields& f, const PositionTargetFields& t) {
  f["time_boot_ms"] = num(t.time_boot_ms);
  f["x"] = bits(t.x);
  f["y"] = bits(t.y);
  f["z"] = bits(t.z);
  f["vx"] = bits(t.vx);
  f["vy"] = bits(t.vy);
  f["vz"] = bits(t.vz);
  f["afx"] = bits(t.afx);
  f["afy"] = bits(t.afy);
  f["afz"] = bits(t.afz);
  f["yaw"] = bits(t.yaw);
  f["yaw_rate"] = bits(t.yaw_rate);
  f["type_mask"] = num(t.type_mask);
  f["coordinate_frame"] = num(t.coordinate_frame);
}

}  // namespace

Fields frame_fields(const Frame& frame) {
  Fields f;
  const MessageInfo* info = message_info(frame.msgid);
  if (info == nullptr) throw std::invalid_argument("no message " + std::to_string(frame.msgid));
  f["name"] = info->name;
  f["seq"] = num(frame.seq);
  f["sysid"] = num(frame.sysid);
  f["compid"] = num(frame.compid);
  if (auto m = decode_as<Heartbeat>(frame)) {
    f["custom_mode"] = num(m->custom_mode);
    f["type"] = num(m->type);
    f["autopilot"] = num(m->autopilot);
    f["base_mode"] = num(m->base_mode);
    f["system_status"] = num(m->system_status);
    f["mavlink_version"] = num(m->mavlink_version);
  } else if (auto a = decode_as<Attitude>(frame)) {
    f["time_boot_ms"] = num(a->time_boot_ms);
    f["roll"] = bits(a->roll);
    f["pitch"] = bits(a->pitch);
    f["yaw"] = bits(a->yaw);
    f["rollspeed"] = bits(a->rollspeed);
    f["pitchspeed"] = bits(a->pitchspeed);
    f["yawspeed"] = bits(a->yawspeed);
  } else if (auto p = decode_as<LocalPositionNed>(frame)) {
    f["time_boot_ms"] = num(p->time_boot_ms);
    f["x"] = bits(p->x);
    f["y"] = bits(p->y);
    f["z"] = bits(p->z);
    f["vx"] = bits(p->vx);
    f["vy"] = bits(p->vy);
    f["vz"] = bits(p->vz);
  } else if (auto c = decode_as<CommandLong>(frame)) {
    const float params[] = {c->param1, c->param2, c->param3, c->param4, c->param5, c->param6, c->param7};
    for (int i = 0; i < 7; ++i) f["param" + std::to_string(i + 1)] = bits(params[i]);
    f["command"] = num(c->command);
    f["target_system"] = num(c->target_system);
    f["target_component"] = num(c->target_component);
    f["confirmation"] = num(c->confirmation);
  } else if (auto k = decode_as<CommandAck>(frame)) {
    f["command"] = num(k->command);
    f["result"] = num(k->result);
    f["progress"] = num(k->progress);
    f["result_param2"] = num(k->result_param2);
    f["target_system"] = num(k->target_system);
    f["target_component"] = num(k->target_component);
  } else if (auto s = decode_as<SetPositionTargetLocalNed>(frame)) {
    put_target(f, *s);
    f["target_system"] = num(s->target_system);
    f["target_component"] = num(s->target_component);
  } else if (auto t = decode_as<PositionTargetLocalNed>(frame)) {
    put_target(f, *t);
  }
  return f;
}

Fields parse_fields_line(const std::string& line) {
  std::istringstream in(line);
  Fields f;
  std::string word;
  in >> word;
  f["name"] = word;
  while (in >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("no '=' in \"" + word + "\" of: " + line);
    f[word.substr(0, eq)] = word.substr(eq + 1);
  }
  return f;
}

std::vector<std::vector<std::uint8_t>> sample_frames(Sender& sender) {
  std::vector<std::vector<std::uint8_t>> frames;
  Heartbeat hb = companion_heartbeat();
  hb.custom_mode = px4_custom_mode({static_cast<std::uint8_t>(Px4MainMode::kAuto), static_cast<std::uint8_t>(Px4AutoSubMode::kLoiter)});
  hb.base_mode = 217;
  hb.system_status = 4;
  frames.push_back(encode_message(sender, hb));

  Attitude att;
  att.time_boot_ms = 987654;
  att.roll = 0.1f;
  att.pitch = -0.2f;
  att.yaw = 3.1f;
  att.rollspeed = 1e-5f;
  att.pitchspeed = -4.0f;  // yawspeed 0: the payload ends in zeros
  frames.push_back(encode_message(sender, att));

  LocalPositionNed pos;
  pos.time_boot_ms = 4294967295u;
  pos.x = 100.25f;
  pos.y = -7.5f;
  pos.z = -2.0f;
  pos.vx = 0.3f;
  pos.vy = -0.3f;
  pos.vz = 1e-3f;
  frames.push_back(encode_message(sender, pos));

  frames.push_back(encode_message(sender, set_offboard_mode_command(1, 1)));
  frames.push_back(encode_message(sender, set_message_interval_command(1, 1, 32, 20000.0f)));

  CommandAck ack;  // no extension fields: 3 bytes on the wire
  ack.command = kCmdDoSetMode;
  ack.result = 0;
  frames.push_back(encode_message(sender, ack));
  CommandAck ack_ext;
  ack_ext.command = kCmdComponentArmDisarm;
  ack_ext.result = 1;
  ack_ext.progress = 255;
  ack_ext.result_param2 = -2000000000;
  ack_ext.target_system = 255;
  ack_ext.target_component = 190;
  frames.push_back(encode_message(sender, ack_ext));

  frames.push_back(encode_message(sender, velocity_setpoint_ned({0.5f, -1.25f, 0.2f, 0.4f}, 1234, 1, 1)));

  PositionTargetLocalNed target;
  target.time_boot_ms = 5;
  target.x = -1;
  target.y = 2;
  target.z = 3;
  target.vx = 4;
  target.vy = 5;
  target.vz = 6;
  target.afx = 7;
  target.afy = 8;
  target.afz = 9;
  target.yaw = -3.14f;
  target.yaw_rate = 0.7f;
  target.type_mask = kTypeMaskVelocityYaw;
  target.coordinate_frame = kMavFrameBodyNed;
  frames.push_back(encode_message(sender, target));
  return frames;
}

}  // namespace flisp::mavlink::test
