// The service's `frames` stream (sensorsim/service/framing.py), read incrementally from a fetch
// body: kind (1 ASCII byte), length (uint32 little-endian), payload. The header's NumPy dtype
// (a list of [name, type] pairs, packed little-endian) says where each field sits in a record.

const SIZES = { b1: 1, i1: 1, u1: 1, i2: 2, u2: 2, i4: 4, u4: 4, f4: 4, i8: 8, u8: 8, f8: 8 };

/** Byte offset, size and reader of each field of a packed record type. */
export function recordLayout(dtype) {
  const fields = {};
  let offset = 0;
  for (const [name, type] of dtype) {
    const code = String(type).replace(/^[<>|=]/, "");
    const size = SIZES[code];
    if (!size) throw new Error(`the stream's field ${name} has a type the viewer cannot read: ${type}`);
    fields[name] = { offset, size, code };
    offset += size;
  }
  return { fields, itemsize: offset };
}

/** A function (view, byteOffset) -> number for one field code (little-endian). */
export function fieldReader(code) {
  switch (code) {
    case "f4": return (v, o) => v.getFloat32(o, true);
    case "f8": return (v, o) => v.getFloat64(o, true);
    case "u1": case "b1": return (v, o) => v.getUint8(o);
    case "i1": return (v, o) => v.getInt8(o);
    case "u2": return (v, o) => v.getUint16(o, true);
    case "i2": return (v, o) => v.getInt16(o, true);
    case "u4": return (v, o) => v.getUint32(o, true);
    case "i4": return (v, o) => v.getInt32(o, true);
    case "u8": return (v, o) => Number(v.getBigUint64(o, true));
    case "i8": return (v, o) => Number(v.getBigInt64(o, true));
    default: throw new Error(`no reader for field type ${code}`);
  }
}

const decoder = new TextDecoder();

/**
 * Reads a frames body chunk by chunk and calls handlers.header(json), handlers.sweep(json),
 * handlers.data(DataView of whole records), handlers.end(json). An `E` frame or a body cut
 * short throws an Error carrying the server's {error, detail, field} as `problem`.
 */
export async function readFrames(body, handlers) {
  const reader = body.getReader();
  let pending = new Uint8Array(0);
  let ended = false;
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    pending = concat(pending, value);
    let at = 0;
    while (pending.length - at >= 5) {
      const view = new DataView(pending.buffer, pending.byteOffset + at, 5);
      const kind = String.fromCharCode(view.getUint8(0));
      const length = view.getUint32(1, true);
      if (pending.length - at - 5 < length) break;
      const payload = pending.subarray(at + 5, at + 5 + length);
      at += 5 + length;
      if (kind === "D") {
        handlers.data(new DataView(payload.buffer, payload.byteOffset, payload.byteLength));
      } else {
        const json = JSON.parse(decoder.decode(payload));
        if (kind === "H") handlers.header(json);
        else if (kind === "S") handlers.sweep(json);
        else if (kind === "Z") { handlers.end(json); ended = true; }
        else if (kind === "E") {
          const error = new Error(`${json.error}: ${json.detail}`);
          error.problem = json;
          throw error;
        } else throw new Error(`unknown frame kind ${JSON.stringify(kind)}`);
      }
    }
    pending = pending.slice(at);
  }
  if (!ended) {
    const error = new Error("the scan stream ended before its end frame (cut off)");
    error.problem = { error: "truncated", detail: error.message, field: null };
    throw error;
  }
}

function concat(a, b) {
  if (a.length === 0) return b;
  const out = new Uint8Array(a.length + b.length);
  out.set(a, 0);
  out.set(b, a.length);
  return out;
}
