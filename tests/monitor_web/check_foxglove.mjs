// An independent Foxglove WebSocket client for tests/monitor_web: Foxglove's
// own @foxglove/ws-protocol (FoxgloveClient over `ws`) connects, subscribes
// to every advertised channel, and decodes each message with protobufjs from
// the schema the channel advertised (a base64 FileDescriptorSet).
//   node check_foxglove.mjs URL NODE_DIR CHANNELS PER_CHANNEL
// NODE_DIR: the folder whose node_modules hold the packages (tests/node).
// Prints one JSON line per event: {"serverInfo":...}, {"status":...}, and
// {"topic","schemaName","timestamp","message"} per decoded message; exits 0
// once PER_CHANNEL messages of each of CHANNELS channels are decoded.
import { createRequire } from "node:module";
import path from "node:path";

const [url, nodeDir, channelsText, perChannelText] = process.argv.slice(2);
const require = createRequire(path.join(path.resolve(nodeDir), "package.json"));
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const WebSocket = require("ws");
const protobuf = require("protobufjs");
require("protobufjs/ext/descriptor");

const expectedChannels = Number(channelsText);
const perChannel = Number(perChannelText);
const subscriptions = new Map(); // subscription id -> { channel, type, decoded }

const fail = (why) => {
  console.log(JSON.stringify({ error: why }));
  process.exit(1);
};
setTimeout(() => fail("timed out"), 30000).unref();

const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
client.on("error", (e) => fail(`client error: ${e}`));
client.on("close", () => fail("closed by the server"));
client.on("serverInfo", (info) => console.log(JSON.stringify({ serverInfo: info, protocol: ws.protocol })));
client.on("status", (status) => console.log(JSON.stringify({ status })));
client.on("advertise", (channels) => {
  for (const channel of channels) {
    if (channel.encoding !== "protobuf") fail(`channel ${channel.topic}: encoding ${channel.encoding}`);
    const root = protobuf.Root.fromDescriptor(Buffer.from(channel.schema, "base64"), { keepCase: true });
    const type = root.lookupType(channel.schemaName);
    subscriptions.set(client.subscribe(channel.id), { channel, type, decoded: 0 });
  }
});
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const sub = subscriptions.get(subscriptionId);
  if (sub === undefined) fail(`message for unknown subscription ${subscriptionId}`);
  if (sub.decoded >= perChannel) return;
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  const message = sub.type.toObject(sub.type.decode(bytes), { longs: String, enums: String, bytes: String, defaults: true });
  sub.decoded += 1;
  console.log(JSON.stringify({ topic: sub.channel.topic, schemaName: sub.channel.schemaName, timestamp: timestamp.toString(), message }));
  const done = [...subscriptions.values()].filter((s) => s.decoded >= perChannel).length;
  if (subscriptions.size === expectedChannels && done === expectedChannels) process.exit(0);
});
