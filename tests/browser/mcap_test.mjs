// A turf recording read back with @mcap/core (issue 14): magic and footer, Foxglove schema names
// and encodings, every message parses as JSON, log times never decrease per channel, images
// decode (JPEG FF D8, PNG 89 50 4E 47), message counts per channel (camera = the frames the run
// reported), and the indexed reader agrees with the stream reader.
// Usage: node mcap_test.mjs FILE.mcap FRAMES
import { readFile } from "node:fs/promises";
import { McapStreamReader, McapIndexedReader, TempBuffer } from "@mcap/core";

const [file, framesText] = process.argv.slice(2);
const frames = +framesText;
const fail = (m) => { console.error("mcap_test: FAIL: " + m); process.exit(1); };
const bytes = await readFile(file);
const rd = new McapStreamReader({ validateCrcs: true });
rd.append(bytes);
const schemas = new Map(), channels = new Map(), counts = new Map(), last = new Map();
let n = 0;
for (let r; (r = rd.nextRecord()); ) {
  if (r.type === "Schema") schemas.set(r.id, r);
  else if (r.type === "Channel") channels.set(r.id, r);
  else if (r.type === "Message") {
    const ch = channels.get(r.channelId), sc = schemas.get(ch.schemaId);
    if (sc.encoding !== "jsonschema" || ch.messageEncoding !== "json") fail("encoding of " + ch.topic);
    const msg = JSON.parse(new TextDecoder().decode(r.data));
    if (last.has(ch.topic) && r.logTime < last.get(ch.topic)) fail("log time decreases on " + ch.topic);
    last.set(ch.topic, r.logTime);
    counts.set(ch.topic, (counts.get(ch.topic) || 0) + 1);
    if (ch.topic.endsWith("/camera") && counts.get(ch.topic) === 1) {
      const img = Buffer.from(msg.data, "base64");
      if (msg.format !== "jpeg" || img[0] !== 0xff || img[1] !== 0xd8) fail("camera is not JPEG");
    }
    if (ch.topic.endsWith("/labels") && counts.get(ch.topic) === 1) {
      const img = Buffer.from(msg.data, "base64");
      if (msg.format !== "png" || img.readUInt32BE(0) !== 0x89504e47) fail("labels are not PNG");
    }
    if (ch.topic.endsWith("/camera_raw") && Buffer.from(msg.data, "base64").length !== msg.width * msg.height * 2) fail("raw frame size");
    n++;
  }
}
if (!rd.done()) fail("truncated: no footer/magic");
const byTopic = Object.fromEntries([...channels.values()].map((c) => [c.topic, schemas.get(c.schemaId).name]));
const want = {
  "/robot0/camera": "foxglove.CompressedImage", "/robot0/camera_raw": "foxglove.RawImage",
  "/robot0/labels": "foxglove.CompressedImage", "/robot0/grid": "foxglove.Grid",
  "/robot0/scene": "foxglove.SceneUpdate", "/robot0/telemetry": "turf.AgentTelemetry",
  "/robot0/proprioception": "turf.Proprioception", "/tf": "foxglove.FrameTransform",
  "/truth/scene": "foxglove.SceneUpdate", "/log": "foxglove.Log",
};
for (const [t, s] of Object.entries(want)) if (byTopic[t] !== s) fail(`channel ${t}: schema ${byTopic[t]}, want ${s}`);
for (const s of schemas.values()) if (!JSON.parse(new TextDecoder().decode(s.data)).properties) fail("schema without properties: " + s.name);
const c = (t) => counts.get(t) || 0;
if (c("/robot0/camera") !== frames || c("/robot0/camera_raw") !== frames || c("/robot0/proprioception") !== frames)
  fail(`camera messages ${c("/robot0/camera")}, run reported ${frames} frames`);
if (c("/robot0/grid") !== Math.ceil(frames / 3)) fail("grid messages " + c("/robot0/grid"));
if (c("/log") !== 2) fail("log messages " + c("/log"));
const idx = await McapIndexedReader.Initialize({ readable: new TempBuffer(bytes) });
if (Number(idx.statistics.messageCount) !== n) fail(`statistics ${idx.statistics.messageCount} != ${n}`);
let k = 0;
for await (const m of idx.readMessages({ topics: ["/robot0/camera"] })) k++;
if (k !== frames) fail("indexed reader camera messages " + k);
console.log(`mcap_test: ${bytes.length} bytes, ${n} messages, ${idx.chunkIndexes.length} chunks; ` +
            Object.entries(Object.fromEntries(counts)).map(([t, v]) => `${t}=${v}`).join(" "));
console.log("mcap_test: OK");
