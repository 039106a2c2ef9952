// node check_mcap.mjs FILE.mcap DUMP.txt
// Reads FILE.mcap with the MCAP project's own TypeScript readers and compares
// every message with DUMP.txt (what our reader gives, from mcap_dump):
//  - McapStreamReader with validateCrcs (chunk CRCs) over the whole file,
//  - McapIndexedReader (summary, chunk and message indexes) with validateCrcs,
//  - the DataEnd CRC (which @mcap/core does not check), recomputed here from
//    the raw bytes, and the footer's summary CRC.
// Each line: "TOPIC LOG_TIME PUBLISH_TIME SIZE CRC32". Exit 0 when all agree.
import { readFile, open } from "node:fs/promises";
import { crc32 } from "node:zlib";
import { McapStreamReader, McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";

const [file, dumpFile] = process.argv.slice(2);
if (!file || !dumpFile) {
  console.error("usage: node check_mcap.mjs FILE.mcap DUMP.txt");
  process.exit(2);
}
const failures = [];
const fail = (what) => failures.push(what);

const bytes = new Uint8Array(await readFile(file));
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
const decompressHandlers = await loadDecompressHandlers();
const line = (topic, m) => `${topic} ${m.logTime} ${m.publishTime} ${m.data.byteLength} ${crc32(m.data)}`;

// 1. The DataEnd CRC: walk the records from after the magic to DataEnd (0x0F).
let offset = 8;
let dataEnd = -1;
while (offset + 9 <= bytes.length) {
  const opcode = bytes[offset];
  const length = Number(view.getBigUint64(offset + 1, true));
  if (opcode === 0x0f) {
    dataEnd = offset;
    break;
  }
  offset += 9 + length;
}
let dataEndCrc = "absent";
if (dataEnd < 0) {
  fail("no DataEnd record found walking the data section");
} else {
  const stored = view.getUint32(dataEnd + 9, true);
  const computed = crc32(bytes.subarray(0, dataEnd));
  dataEndCrc = stored.toString();
  if (stored === 0) fail("DataEnd CRC is 0 (not computed)");
  else if (stored !== computed) fail(`DataEnd CRC ${stored} but the data section gives ${computed}`);
}
// The footer's summary CRC: from summary_start to the footer's summary_crc field.
const footer = bytes.length - 8 - 29;
const summaryStart = Number(view.getBigUint64(footer + 9, true));
const summaryCrc = view.getUint32(footer + 25, true);
if (summaryCrc !== crc32(bytes.subarray(summaryStart, footer + 25))) fail("footer summary CRC mismatch");

// 2. The stream reader, CRCs validated, every record in file order.
const streamLines = [];
{
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  const topics = new Map();
  let record;
  while ((record = reader.nextRecord()) !== undefined) {
    if (record.type === "Channel") topics.set(record.id, record.topic);
    if (record.type === "Message") streamLines.push(line(topics.get(record.channelId), record));
  }
  if (!reader.done()) fail(`stream reader stopped with ${reader.bytesRemaining()} bytes unread`);
}

// 3. The indexed reader: summary, chunk indexes, message indexes; log-time order.
const indexedLines = [];
let statisticsCount = -1n;
{
  const handle = await open(file, "r");
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
    statisticsCount = reader.statistics?.messageCount ?? -1n;
    let last = -1n;
    for await (const m of reader.readMessages({ validateCrcs: true })) {
      if (m.logTime < last) fail(`indexed reader: log time ${m.logTime} after ${last}`);
      last = m.logTime;
      indexedLines.push(line(reader.channelsById.get(m.channelId).topic, m));
    }
  } finally {
    await handle.close();
  }
}

// 4. Compare with ours. Messages with equal log times may come in either order.
const ours = (await readFile(dumpFile, "utf8")).split("\n").filter((l) => l.length > 0);
const sorted = (lines) => [...lines].sort();
const same = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
if (!same(sorted(ours), sorted(streamLines))) fail(`stream reader: ${streamLines.length} messages differ from ours (${ours.length})`);
if (!same(sorted(ours), sorted(indexedLines))) fail(`indexed reader: ${indexedLines.length} messages differ from ours (${ours.length})`);
if (statisticsCount !== BigInt(ours.length)) fail(`Statistics message_count ${statisticsCount}, ours ${ours.length}`);

if (failures.length > 0) {
  for (const f of failures) console.error(`check_mcap: ${file}: ${f}`);
  process.exit(1);
}
console.log(`check_mcap: ${file}: OK: ${ours.length} messages identical in McapStreamReader, McapIndexedReader ` +
  `and ours (CRCs validated), DataEnd CRC ${dataEndCrc} checked`);
