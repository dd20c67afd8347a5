// A small OpenEXR reader for what the service writes (scanline images, NONE / ZIPS / ZIP
// compression, HALF / FLOAT / UINT channels), following the OpenEXR file layout document:
// magic, version, attributes until an empty name, the line offset table, then chunks of
// (y, size, data) with each line's channels in the channel list's (alphabetical) order.
import { unzlibSync } from "three/examples/jsm/libs/fflate.module.js";

const MAGIC = 20000630;
const COMPRESSION = { 0: ["none", 1], 2: ["zips", 1], 3: ["zip", 16] };
const NAMES = ["none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab", "htj2k"];
const SAMPLE_BYTES = { 0: 4, 1: 2, 2: 4 }; // UINT, HALF, FLOAT

/** {width, height, channels: {name: Float32Array (row-major, NaN kept)}, header: {...}} */
export function decodeExr(arrayBuffer) {
  const view = new DataView(arrayBuffer);
  const bytes = new Uint8Array(arrayBuffer);
  if (view.byteLength < 8 || view.getInt32(0, true) !== MAGIC) throw new Error("not an OpenEXR file");
  const flags = view.getUint32(4, true);
  if (flags & 0x200) throw new Error("tiled OpenEXR images are not supported by the viewer");
  if (flags & 0x1800) throw new Error("multi-part or deep OpenEXR files are not supported by the viewer");
  let at = 8;
  const text = () => {
    const end = bytes.indexOf(0, at);
    if (end < 0) throw new Error("OpenEXR header cut short");
    const s = new TextDecoder().decode(bytes.subarray(at, end));
    at = end + 1;
    return s;
  };
  const header = {};
  let channels = null;
  let compression = 0;
  let window = null;
  for (;;) {
    const name = text();
    if (name === "") break;
    const type = text();
    const size = view.getInt32(at, true);
    at += 4;
    const start = at;
    if (type === "chlist") {
      channels = [];
      let c = start;
      while (bytes[c] !== 0) {
        const end = bytes.indexOf(0, c);
        const cname = new TextDecoder().decode(bytes.subarray(c, end));
        const pixelType = view.getInt32(end + 1, true);
        const xs = view.getInt32(end + 1 + 8, true);
        const ys = view.getInt32(end + 1 + 12, true);
        if (xs !== 1 || ys !== 1) throw new Error(`EXR channel ${cname} is subsampled; not supported`);
        channels.push({ name: cname, pixelType });
        c = end + 1 + 16;
      }
    } else if (type === "compression") {
      compression = bytes[start];
    } else if (type === "box2i" && name === "dataWindow") {
      window = [0, 1, 2, 3].map((k) => view.getInt32(start + 4 * k, true));
    } else {
      header[name] = attribute(view, bytes, type, start, size);
    }
    at = start + size;
  }
  if (!channels || !window) throw new Error("OpenEXR header without channels or dataWindow");
  if (!(compression in COMPRESSION)) {
    throw new Error(`EXR compression ${NAMES[compression] ?? compression} is not supported by the viewer (none, zips, zip are)`);
  }
  const [, linesPerChunk] = COMPRESSION[compression];
  const width = window[2] - window[0] + 1;
  const height = window[3] - window[1] + 1;
  const out = {};
  for (const ch of channels) {
    if (!(ch.pixelType in SAMPLE_BYTES)) throw new Error(`EXR channel ${ch.name} has unknown pixel type`);
    out[ch.name] = new Float32Array(width * height);
  }
  const chunks = Math.ceil(height / linesPerChunk);
  for (let k = 0; k < chunks; k++) {
    const offset = Number(view.getBigUint64(at + 8 * k, true));
    const y0 = view.getInt32(offset, true) - window[1];
    const size = view.getInt32(offset + 4, true);
    let data = bytes.subarray(offset + 8, offset + 8 + size);
    const lines = Math.min(linesPerChunk, height - y0);
    const expected = lines * width * channels.reduce((s, ch) => s + SAMPLE_BYTES[ch.pixelType], 0);
    if (compression !== 0 && size < expected) data = unpredict(unzlibSync(data));
    if (data.length !== expected) throw new Error(`EXR chunk ${k} holds ${data.length} bytes, not ${expected}`);
    const block = new DataView(data.buffer, data.byteOffset, data.byteLength);
    let p = 0;
    for (let line = 0; line < lines; line++) {
      const row = (y0 + line) * width;
      for (const ch of channels) {
        const target = out[ch.name];
        for (let x = 0; x < width; x++) {
          if (ch.pixelType === 2) { target[row + x] = block.getFloat32(p, true); p += 4; }
          else if (ch.pixelType === 1) { target[row + x] = half(block.getUint16(p, true)); p += 2; }
          else { target[row + x] = block.getUint32(p, true); p += 4; }
        }
      }
    }
  }
  return { width, height, channels: out, header };
}

// ZIP and ZIPS store deltas of bytes split into two interleaved halves: undo both.
function unpredict(t) {
  for (let i = 1; i < t.length; i++) t[i] = (t[i - 1] + t[i] - 128) & 0xff;
  const out = new Uint8Array(t.length);
  let a = 0;
  let b = (t.length + 1) >> 1;
  for (let s = 0; s < t.length;) {
    out[s++] = t[a++];
    if (s < t.length) out[s++] = t[b++];
  }
  return out;
}

function half(h) {
  const sign = h & 0x8000 ? -1 : 1;
  const exponent = (h >> 10) & 0x1f;
  const fraction = h & 0x3ff;
  if (exponent === 0) return sign * 2 ** -14 * (fraction / 1024);
  if (exponent === 31) return fraction ? NaN : sign * Infinity;
  return sign * 2 ** (exponent - 15) * (1 + fraction / 1024);
}

function attribute(view, bytes, type, at, size) {
  const floats = (n, get, width) => Array.from({ length: n }, (_, k) => get.call(view, at + width * k, true));
  switch (type) {
    case "float": return view.getFloat32(at, true);
    case "double": return view.getFloat64(at, true);
    case "int": return view.getInt32(at, true);
    case "string": return new TextDecoder().decode(bytes.subarray(at, at + size));
    case "v2f": return floats(2, view.getFloat32, 4);
    case "v3f": return floats(3, view.getFloat32, 4);
    case "v2d": return floats(2, view.getFloat64, 8);
    case "v3d": return floats(3, view.getFloat64, 8);
    case "floatvector": return floats(size / 4, view.getFloat32, 4);
    default: return undefined;
  }
}
