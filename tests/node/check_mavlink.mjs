// node check_mavlink.mjs decode FILE
// node check_mavlink.mjs encode FILE
// The independent side of tests/mavlink/mavlink_independent_test.cc, with the
// npm package node-mavlink (its minimal and common registries):
//  - decode: FILE holds frames our encoder wrote; they go through
//    MavLinkPacketSplitter (which checks each CRC with its own CRC_EXTRA table)
//    and MavLinkPacketParser, and every message is printed, one line each;
//  - encode: writes frames made by node-mavlink's serializer (MavLinkProtocolV2,
//    which also cuts trailing zeros) into FILE, one per message kind, and prints
//    what it wrote, in the same form.
// A line: "NAME seq=N sysid=N compid=N field=value ...", fields by their
// common.xml names; integers in decimal, floats as their IEEE bits (0x%08x), so
// both sides compare exactly. "CRC_ERROR" lines for frames whose CRC fails.
import { readFile, writeFile } from "node:fs/promises";
import { Readable } from "node:stream";
import { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } from "node-mavlink";

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY };
const [mode, file] = process.argv.slice(2);
if (!["decode", "encode"].includes(mode) || !file) {
  console.error("usage: node check_mavlink.mjs decode|encode FILE");
  process.exit(2);
}

const floatBits = (value) => {
  const b = Buffer.alloc(4);
  b.writeFloatLE(value);
  return "0x" + b.readUInt32LE().toString(16).padStart(8, "0");
};

const describe = (clazz, message, seq, sysid, compid) => {
  const fields = clazz.FIELDS.map((f) => {
    const v = message[f.name];
    return `${f.source}=${f.type === "float" ? floatBits(v) : String(v)}`;
  });
  return `${clazz.MSG_NAME} seq=${seq} sysid=${sysid} compid=${compid} ${fields.join(" ")}`;
};

if (mode === "decode") {
  const bytes = await readFile(file);
  const lines = [];
  const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => lines.push("CRC_ERROR") });
  const parser = Readable.from([bytes]).pipe(splitter).pipe(new MavLinkPacketParser());
  for await (const packet of parser) {
    const clazz = REGISTRY[packet.header.msgid];
    if (!clazz) {
      lines.push(`UNKNOWN msgid=${packet.header.msgid}`);
      continue;
    }
    const message = packet.protocol.data(packet.payload, clazz);
    const h = packet.header;
    lines.push(describe(clazz, message, h.seq, h.sysid, h.compid));
  }
  console.log(lines.join("\n"));
  process.exit(0);
}

// encode: one message of each kind, with values in every field (some left 0
// so trailing zeros are cut on the wire), given by their common.xml names.
const make = (clazz, values) => {
  const message = new clazz();
  for (const [source, value] of Object.entries(values)) {
    const field = clazz.FIELDS.find((f) => f.source === source);
    if (!field) throw new Error(`${clazz.MSG_NAME} has no field ${source}`);
    message[field.name] = value;
  }
  return message;
};
const messages = [
  make(minimal.Heartbeat, { custom_mode: 0x60000, type: 2, autopilot: 12, base_mode: 157, system_status: 4, mavlink_version: 3 }),
  make(common.Attitude, { time_boot_ms: 123456, roll: 0.1, pitch: -0.25, yaw: 3.0, rollspeed: -1e-3, pitchspeed: 2.5e-7, yawspeed: 0 }),
  make(common.LocalPositionNed, { time_boot_ms: 4000000000, x: 12.5, y: -3.75, z: -1.5, vx: 0.5, vy: -0.125, vz: 0.0625 }),
  make(common.CommandLong, { param1: 1, param2: 6, param5: -7.5, param6: 1e6, command: 176, target_system: 1, target_component: 1 }),
  make(common.CommandAck, { command: 400, result: 4 }),
  make(common.CommandAck, { command: 511, result: 5, progress: 42, result_param2: -123456, target_system: 42, target_component: 191 }),
  make(common.SetPositionTargetLocalNed, { time_boot_ms: 77, target_system: 1, target_component: 1, coordinate_frame: 1, type_mask: 1479, vx: 1.5, vy: -0.5, vz: -0.25, yaw_rate: -0.3 }),
  make(common.PositionTargetLocalNed, { time_boot_ms: 78, coordinate_frame: 1, type_mask: 2503, x: 1, y: 2, z: -3, vx: 0.25, vy: 0.5, vz: -0.75, afx: 0.1, afy: 0.2, afz: 0.3, yaw: 1.25 }),
];
const protocol = new MavLinkProtocolV2(42, 191);
const frames = [];
const lines = [];
messages.forEach((message, i) => {
  const seq = 250 + i; // wraps past 255
  frames.push(protocol.serialize(message, seq & 0xff));
  lines.push(describe(message.constructor, message, seq & 0xff, 42, 191));
});
await writeFile(file, Buffer.concat(frames));
console.log(lines.join("\n"));
