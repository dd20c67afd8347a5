// A streamed cloud in one BufferGeometry: positions and colours in typed arrays allocated once
// for the sweep's ray count (grown only if echoes give more points than rays), filled block by
// block as frames arrive. Beyond `maxPoints` the cloud is decimated: every k-th point is kept,
// k chosen from the rays announced in the header, and the page says so.
import * as THREE from "three";
import { category, ramp } from "./colormap.js";
import { fieldReader, recordLayout } from "./frames.js";

export const RAY_SAMPLES = 600; // rays drawn from the sensor to its hits

export class CloudBuffer {
  constructor(maxPoints, origin) {
    this.maxPoints = maxPoints;
    this.origin = origin; // display origin (the scene anchor), world metres
    this.geometry = new THREE.BufferGeometry();
    this.received = 0; // records of the stream
    this.kept = 0; // points drawn
    this.stride = 1;
    this.rays = [];
    this.sensorPositions = [];
  }

  begin(header) {
    this.header = header;
    const { fields } = recordLayout(header.dtype);
    this.layout = recordLayout(header.dtype);
    this.read = Object.fromEntries(Object.entries(fields).map(([name, f]) => [name, { at: f.offset, get: fieldReader(f.code) }]));
    for (const name of ["x", "y", "z"]) if (!this.read[name]) throw new Error(`the stream has no ${name} field`);
    const announced = Math.max(1, (header.rays_per_sweep ?? 1) * (header.sweeps ?? 1));
    this.stride = Math.max(1, Math.ceil(announced / this.maxPoints));
    this.raySpacing = Math.max(1, Math.ceil(announced / this.stride / RAY_SAMPLES));
    this.allocate(Math.min(announced, this.maxPoints) + 16);
  }

  allocate(capacity) {
    const grow = (old, n) => {
      const next = new Float32Array(n);
      if (old) next.set(old.subarray(0, Math.min(old.length, n)));
      return next;
    };
    this.capacity = capacity;
    this.positions = grow(this.positions, capacity * 3);
    this.colors = grow(this.colors, capacity * 3);
    this.range = grow(this.range, capacity);
    this.intensity = grow(this.intensity, capacity);
    this.ring = grow(this.ring, capacity);
    this.returns = grow(this.returns, capacity);
    this.geometry.dispose();
    this.geometry.setAttribute("position", new THREE.BufferAttribute(this.positions, 3));
    this.geometry.setAttribute("color", new THREE.BufferAttribute(this.colors, 3));
    this.geometry.setDrawRange(0, this.kept);
  }

  /** The pose of the sweep now streaming (an `S` frame). */
  sweep(json) {
    const [qx, qy, qz, qw] = json.orientation;
    this.rotation = new THREE.Matrix3().setFromMatrix4(new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(qx, qy, qz, qw)));
    this.translation = json.position.map((v, k) => v - this.origin[k]);
    this.sensorPositions.push(this.translation);
  }

  /** One `D` frame of whole records. */
  add(view) {
    const { itemsize } = this.layout;
    const count = view.byteLength / itemsize;
    const r = this.read;
    const e = this.rotation ? this.rotation.elements : [1, 0, 0, 0, 1, 0, 0, 0, 1];
    const t = this.translation ?? this.origin.map((v) => -v);
    const world = this.header.frame === "world";
    for (let i = 0; i < count; i++) {
      const index = this.received++;
      if (index % this.stride !== 0) continue;
      const o = i * itemsize;
      const x = r.x.get(view, o + r.x.at);
      const y = r.y.get(view, o + r.y.at);
      const z = r.z.get(view, o + r.z.at);
      if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) continue;
      if (this.kept >= this.capacity) this.allocate(this.capacity * 2);
      const k = this.kept++;
      let wx, wy, wz;
      if (world) {
        wx = x - this.origin[0]; wy = y - this.origin[1]; wz = z - this.origin[2];
      } else {
        // Matrix3.elements is column-major
        wx = e[0] * x + e[3] * y + e[6] * z + t[0];
        wy = e[1] * x + e[4] * y + e[7] * z + t[1];
        wz = e[2] * x + e[5] * y + e[8] * z + t[2];
      }
      this.positions[3 * k] = wx;
      this.positions[3 * k + 1] = wy;
      this.positions[3 * k + 2] = wz;
      this.range[k] = r.range ? r.range.get(view, o + r.range.at) : world ? Math.hypot(wx - t[0], wy - t[1], wz - t[2]) : Math.hypot(x, y, z);
      this.intensity[k] = r.intensity ? r.intensity.get(view, o + r.intensity.at) : 0;
      this.ring[k] = r.ring ? r.ring.get(view, o + r.ring.at) : 0;
      this.returns[k] = r.return_number ? r.return_number.get(view, o + r.return_number.at) : 1;
      if (k % this.raySpacing === 0) this.rays.push(t[0], t[1], t[2], wx, wy, wz);
    }
  }

  /** Colours by "range", "intensity", "ring" or "return"; then uploads what changed. */
  paint(mode) {
    const n = this.kept;
    const values = { range: this.range, intensity: this.intensity, ring: this.ring, return: this.returns }[mode];
    let lo = Infinity;
    let hi = -Infinity;
    for (let k = 0; k < n; k++) {
      const v = values[k];
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    if (mode === "intensity") { lo = 0; hi = Math.max(hi, 1e-6); }
    if (mode === "range") lo = 0;
    const span = hi > lo ? hi - lo : 1;
    for (let k = 0; k < n; k++) {
      if (mode === "return") category(values[k], this.colors, 3 * k);
      else ramp((values[k] - lo) / span, this.colors, 3 * k);
    }
    this.scale = { mode, lo, hi };
    const position = this.geometry.getAttribute("position");
    const color = this.geometry.getAttribute("color");
    position.needsUpdate = true;
    color.needsUpdate = true;
    this.geometry.setDrawRange(0, n);
    this.geometry.computeBoundingSphere();
  }
}
