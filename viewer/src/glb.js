// Reads the display mesh the service sends (GET /v1/scenes/{id}/mesh, sensorsim/viewer/glb.py):
// a binary glTF 2.0 whose meshes each have float32 POSITION and uint32 indices, under nodes
// whose translation is the scene's anchor. The viewer draws in the scene's own z-up frame
// relative to that anchor, so it reads the anchor and ignores the root's z-up-to-y-up turn.

/** {anchor: [x, y, z], meshes: [{name, positions: Float32Array, indices: Uint32Array}]} */
export function decodeGlb(arrayBuffer) {
  const view = new DataView(arrayBuffer);
  if (view.byteLength < 20 || view.getUint32(0, true) !== 0x46546c67) throw new Error("not a binary glTF file");
  let at = 12;
  let json = null;
  let bin = null;
  while (at + 8 <= view.byteLength) {
    const length = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const start = at + 8;
    if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(new Uint8Array(arrayBuffer, start, length)));
    else if (type === 0x004e4942) bin = { start, length };
    at = start + length;
  }
  if (!json) throw new Error("binary glTF without a JSON chunk");
  const accessor = (index, Kind, components) => {
    const a = json.accessors[index];
    const b = json.bufferViews[a.bufferView];
    const offset = bin.start + (b.byteOffset ?? 0) + (a.byteOffset ?? 0);
    return new Kind(arrayBuffer.slice(offset, offset + a.count * components * Kind.BYTES_PER_ELEMENT));
  };
  const meshes = [];
  let anchor = [0, 0, 0];
  for (const node of json.nodes ?? []) {
    if (node.mesh === undefined) continue;
    anchor = node.translation ?? anchor;
    const mesh = json.meshes[node.mesh];
    for (const primitive of mesh.primitives) {
      meshes.push({
        name: mesh.name ?? "",
        positions: accessor(primitive.attributes.POSITION, Float32Array, 3),
        indices: accessor(primitive.indices, Uint32Array, 1),
      });
    }
  }
  return { anchor, meshes, extras: json.asset?.extras ?? {} };
}
