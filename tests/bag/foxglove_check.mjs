// Manual check (not in CI: needs npm): decode an uncompressed bag with the stack Foxglove uses,
// @mcap/core's indexed reader + @foxglove/rosmsg + @foxglove/rosmsg2-serialization.
// Setup: npm install @mcap/core@2.2.2 @foxglove/rosmsg@5.0.5 @foxglove/rosmsg2-serialization@3.1.0
// Usage: NODE_PATH=<that>/node_modules node tests/bag/foxglove_check.mjs FILE.mcap  -> JSON summary
import { createRequire } from "node:module";
import { open } from "node:fs/promises";

const require = createRequire(process.env.NODE_PATH ? process.env.NODE_PATH + "/" : import.meta.url);
const { McapIndexedReader } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const handle = await open(process.argv[2], "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, length) => {
    const buf = new Uint8Array(Number(length));
    await handle.read(buf, 0, Number(length), Number(offset));
    return buf;
  },
};
const reader = await McapIndexedReader.Initialize({ readable });
const readers = new Map();
const out = { profile: reader.header.profile, counts: {}, first: {} };
for await (const m of reader.readMessages()) {
  const ch = reader.channelsById.get(m.channelId);
  const schema = reader.schemasById.get(ch.schemaId);
  if (!readers.has(ch.id)) {
    const text = new TextDecoder().decode(schema.data);
    readers.set(ch.id, new MessageReader(parse(text, { ros2: true })));
  }
  const msg = readers.get(ch.id).readMessage(m.data);
  out.counts[ch.topic] = (out.counts[ch.topic] ?? 0) + 1;
  if (!(ch.topic in out.first)) {
    out.first[ch.topic] = msg.data instanceof Uint8Array ? { ...msg, data: `${msg.data.length} bytes` } : msg;
  }
}
console.log(JSON.stringify(out, (k, v) => (typeof v === "bigint" ? v.toString() : v)));
