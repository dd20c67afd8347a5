// The sensorsim viewer: a scene's mesh, a scan streamed over the service's frames format and
// drawn as it arrives, a depth image decoded from its EXR. Served at /viewer by the service and
// by `sensorsim view FILE` (local mode: ?local=1, the file comes from /viewer/local/...).
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { Api, ApiError } from "./api.js";
import { CloudBuffer } from "./cloud.js";
import { ramp } from "./colormap.js";
import { decodeExr } from "./exr.js";
import { readFrames } from "./frames.js";
import { decodeGlb } from "./glb.js";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const MAX_POINTS = Math.max(1, Number(params.get("max_points")) || 2_000_000);
const BUILTIN = ["builtin:street", "builtin:terrain"];
const POSE_INPUTS = ["px", "py", "pz", "qx", "qy", "qz", "qw"];
const BACKGROUND = 0x15181d;

const api = new Api(askKey);
const state = { origin: [0, 0, 0], cloud: null, sceneId: null, sensors: [] };

// ------------------------------------------------------------------------------ 3D view

const canvas = $("view");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(BACKGROUND);
const world = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(60, 1, 0.05, 5000);
camera.up.set(0, 0, 1); // the scene's frame is z up (REP 103)
camera.position.set(-25, -25, 20);
const controls = new OrbitControls(camera, canvas);
controls.target.set(0, 0, 0);
world.add(new THREE.HemisphereLight(0xdde6ff, 0x30302a, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.2);
sun.position.set(50, -30, 80);
world.add(sun);
const meshGroup = new THREE.Group();
const cloudGroup = new THREE.Group();
world.add(meshGroup, cloudGroup);
const marker = new THREE.Group();
marker.add(new THREE.Mesh(new THREE.SphereGeometry(0.35, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff5a36 })));
marker.add(new THREE.AxesHelper(1.5));
world.add(marker);
const pointsMaterial = new THREE.PointsMaterial({ size: 2.5, sizeAttenuation: false, vertexColors: true });

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
}
renderer.setAnimationLoop(() => {
  resize();
  controls.update();
  renderer.render(world, camera);
});

// ------------------------------------------------------------------------------ status

function status(text, stateName = "busy") {
  $("status").textContent = text;
  $("status").dataset.state = stateName;
}

function showError(error) {
  const box = $("error");
  const problem = error instanceof ApiError || error.problem ? error.problem : { error: "error", detail: String(error.message ?? error), field: null };
  box.hidden = false;
  box.dataset.status = error.status ?? "";
  box.dataset.field = problem.field ?? "";
  $("error-code").textContent = `${error.status ? error.status + " " : ""}${problem.error}`;
  $("error-field").textContent = problem.field ? `field: ${problem.field}` : "";
  $("error-detail").textContent = problem.detail;
  status("failed", "error");
}

function clearError() {
  $("error").hidden = true;
}

function askKey(message) {
  return new Promise((resolve) => {
    const dialog = $("key-dialog");
    dialog.dataset.asked = String(Number(dialog.dataset.asked ?? 0) + 1);
    $("key-message").textContent = message;
    $("key-input").value = "";
    dialog.hidden = false;
    $("key-input").focus();
    const done = (value) => {
      dialog.hidden = true;
      $("key-form").onsubmit = null;
      $("key-cancel").onclick = null;
      resolve(value);
    };
    $("key-form").onsubmit = (event) => {
      event.preventDefault();
      done($("key-input").value.trim() || null);
    };
    $("key-cancel").onclick = () => done(null);
  });
}

// ------------------------------------------------------------------------------ scene mesh

function showMesh(glb) {
  meshGroup.clear();
  state.origin = glb.anchor;
  // pushed back in depth, so that points lying on a surface are drawn over it, not into it
  const material = new THREE.MeshLambertMaterial({ color: 0x6b737d, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 2 });
  const box = new THREE.Box3();
  for (const part of glb.meshes) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(part.positions, 3));
    geometry.setIndex(new THREE.BufferAttribute(part.indices, 1));
    geometry.computeVertexNormals();
    geometry.computeBoundingBox();
    box.union(geometry.boundingBox);
    meshGroup.add(new THREE.Mesh(geometry, material));
  }
  const note = glb.extras.decimated ? ` (shown decimated: ${glb.extras.triangles_shown.toLocaleString()} of ${glb.extras.triangles.toLocaleString()} triangles)` : "";
  $("mesh-note").textContent = `${glb.extras.triangles_shown?.toLocaleString() ?? "?"} triangles${note}`;
  return box;
}

async function loadMesh(path) {
  const response = await api.fetch(path);
  return showMesh(decodeGlb(await response.arrayBuffer()));
}

// ------------------------------------------------------------------------------ pose

function readPose() {
  const v = POSE_INPUTS.map((id) => Number($(id).value));
  if (v.some((x) => !Number.isFinite(x))) throw new Error("the pose fields must be numbers");
  return { position: v.slice(0, 3), orientation: v.slice(3) };
}

function writePose(values) {
  POSE_INPUTS.forEach((id, k) => {
    if (values[k] !== undefined) $(id).value = String(values[k]);
  });
  placeMarker();
}

function placeMarker() {
  const v = POSE_INPUTS.map((id) => Number($(id).value));
  marker.position.set(v[0] - state.origin[0], v[1] - state.origin[1], v[2] - state.origin[2]);
  const q = new THREE.Quaternion(v[3], v[4], v[5], v[6]);
  if (q.length() > 0) marker.quaternion.copy(q.normalize());
}

function parsePoseParam(text) {
  const values = text.split(",").map(Number);
  if (!(values.length === 3 || values.length === 7) || values.some((x) => !Number.isFinite(x))) {
    throw new ApiError(0, { error: "invalid_link", detail: `pose must be x,y,z or x,y,z,qx,qy,qz,qw, got ${JSON.stringify(text)}`, field: "pose" });
  }
  return values.length === 3 ? [...values, 0, 0, 0, 1] : values;
}

// Drag the marker: it slides in the horizontal plane at its height; the pose fields follow.
const raycaster = new THREE.Raycaster();
let dragging = null;
function pointer(event) {
  const rect = canvas.getBoundingClientRect();
  return new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
}
canvas.addEventListener("pointerdown", (event) => {
  raycaster.setFromCamera(pointer(event), camera);
  if (raycaster.intersectObject(marker, true).length) {
    dragging = new THREE.Plane(new THREE.Vector3(0, 0, 1), -marker.position.z);
    controls.enabled = false;
    canvas.setPointerCapture(event.pointerId);
  }
});
canvas.addEventListener("pointermove", (event) => {
  if (!dragging) return;
  raycaster.setFromCamera(pointer(event), camera);
  const hit = new THREE.Vector3();
  if (raycaster.ray.intersectPlane(dragging, hit)) {
    writePose([+(hit.x + state.origin[0]).toFixed(3), +(hit.y + state.origin[1]).toFixed(3)]);
  }
});
canvas.addEventListener("pointerup", () => {
  if (!dragging) return;
  dragging = null;
  controls.enabled = true;
  if ($("auto-scan").checked) scan().catch(showError);
});

// ------------------------------------------------------------------------------ scans

function sensorOfForm() {
  const choice = $("sensor").value;
  if (choice !== "(inline)") return choice;
  try {
    return JSON.parse($("config").value);
  } catch (error) {
    throw new ApiError(0, { error: "invalid_config", detail: `the pasted config is not JSON: ${error.message}`, field: "sensor" });
  }
}

async function sceneIdOf(choice) {
  if (!choice.startsWith("builtin:")) return choice;
  const record = await (await api.fetch(`/v1/scenes/builtin/${encodeURIComponent(choice.slice(8))}`, { method: "POST" })).json();
  return record.id;
}

async function ensureScene() {
  const choice = $("scene").value;
  if (!choice) throw new ApiError(0, { error: "no_scene", detail: "pick or upload a scene first", field: "scene" });
  const id = await sceneIdOf(choice);
  if (id !== state.sceneId) {
    status("loading the scene's mesh…");
    await loadMesh(`/v1/scenes/${id}/mesh`);
    state.sceneId = id;
    placeMarker();
  }
  return id;
}

function clearCloud() {
  cloudGroup.clear();
  if (state.cloud) state.cloud.geometry.dispose();
  state.cloud = null;
}

/** Streams a frames body into a new cloud, drawing it as blocks arrive. */
async function streamCloud(body) {
  clearCloud();
  const cloud = new CloudBuffer(MAX_POINTS, state.origin);
  state.cloud = cloud;
  const points = new THREE.Points(cloud.geometry, pointsMaterial);
  points.frustumCulled = false;
  cloudGroup.add(points);
  let painted = 0;
  await readFrames(body, {
    header: (h) => cloud.begin(h),
    sweep: (s) => cloud.sweep(s),
    data: (view) => {
      cloud.add(view);
      if (cloud.kept - painted > 20000) {
        cloud.paint($("color-by").value);
        painted = cloud.kept;
        reportCount(cloud, false);
      }
    },
    end: (z) => { cloud.end = z; },
  });
  cloud.paint($("color-by").value);
  points.geometry = cloud.geometry; // the geometry object stays; its attributes may have grown
  drawRays(cloud);
  reportCount(cloud, true);
  colorBar(cloud.scale);
  return cloud;
}

function drawRays(cloud) {
  if (!$("show-rays").checked || cloud.rays.length === 0) return;
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.BufferAttribute(new Float32Array(cloud.rays), 3));
  const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0xffb347, transparent: true, opacity: 0.15 }));
  lines.name = "rays";
  cloudGroup.add(lines);
}

function reportCount(cloud, done) {
  const count = $("point-count");
  count.dataset.count = String(cloud.received);
  count.dataset.drawn = String(cloud.kept);
  count.dataset.done = done ? "1" : "0";
  const decimated = cloud.stride > 1 ? ` — decimated for display: every ${cloud.stride}th point, ${cloud.kept.toLocaleString()} drawn (limit ${MAX_POINTS.toLocaleString()})` : "";
  count.textContent = `${cloud.received.toLocaleString()} points${decimated}`;
}

async function scan() {
  clearError();
  $("depth-panel").hidden = true;
  const id = await ensureScene();
  const sensor = sensorOfForm();
  const pose = readPose();
  placeMarker();
  status("scanning…");
  const started = performance.now();
  const response = await api.postJson(`/v1/scenes/${id}/scan`, {
    sensor,
    pose,
    format: "frames",
    fields: ["x", "y", "z", "intensity", "ring", "time", "range", "return_number"],
    ...randomness(),
  });
  const cloud = await streamCloud(response.body);
  status(`scan done in ${((performance.now() - started) / 1000).toFixed(2)} s`, "done");
  updateLink(sensor, pose);
  return cloud;
}

/** The request's `ideal` and `seed` (a seed as typed: the server checks it). */
function randomness() {
  const seed = $("seed").value.trim();
  return { ideal: $("ideal").checked, ...(seed === "" ? {} : { seed: /^-?\d+$/.test(seed) ? Number(seed) : seed }) };
}

function updateLink(sensor, pose) {
  if (typeof sensor !== "string") return;
  const link = new URLSearchParams({ scene: $("scene").value, sensor, pose: [...pose.position, ...pose.orientation].join(",") });
  if ($("ideal").checked) link.set("ideal", "1");
  if ($("seed").value.trim() !== "") link.set("seed", $("seed").value.trim());
  history.replaceState(null, "", `${location.pathname}?${link}`);
  $("link").href = `${location.pathname}?${link}`;
}

// ------------------------------------------------------------------------------ depth images

async function depth() {
  clearError();
  const id = await ensureScene();
  status("rendering the depth image…");
  const response = await api.postJson(`/v1/scenes/${id}/depth`, { sensor: sensorOfForm(), pose: readPose(), ...randomness() });
  const image = decodeExr(await response.arrayBuffer());
  showImage(image);
  drawFrustum(image);
  status("depth image done", "done");
}

/** A depth camera's viewing pyramid (from the EXR's intrinsics and pose) out to its farthest return. */
function drawFrustum(image) {
  clearCloud();
  const { fx, fy, cx, cy, position, orientation_xyzw: q } = image.header;
  if (![fx, fy, cx, cy].every(Number.isFinite) || !position || !q) return; // a LiDAR's range image has none
  let far = 0;
  for (const v of image.channels.Z) if (v > far) far = v;
  far = far || 5;
  // REP 103 camera body: x forward, y left, z up; pixel (u, v) looks along (1, -(u - cx) / fx, -(v - cy) / fy)
  const corners = [[0, 0], [image.width, 0], [image.width, image.height], [0, image.height]].map(([u, v]) =>
    new THREE.Vector3(far, (-(u - cx) / fx) * far, (-(v - cy) / fy) * far));
  const rotation = new THREE.Quaternion(q[0], q[1], q[2], q[3]);
  const apex = new THREE.Vector3(...position.map((p, k) => p - state.origin[k]));
  const ends = corners.map((c) => c.applyQuaternion(rotation).add(apex));
  const segments = [];
  ends.forEach((end, k) => segments.push(apex, end, end, ends[(k + 1) % 4]));
  const lines = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(segments), new THREE.LineBasicMaterial({ color: 0xffb347, depthTest: false }));
  lines.name = "frustum";
  cloudGroup.add(lines);
}

function showImage(image) {
  const z = image.channels.Z ?? image.channels[Object.keys(image.channels)[0]];
  let lo = Infinity;
  let hi = -Infinity;
  let valid = 0;
  for (const v of z) {
    if (Number.isFinite(v)) {
      valid++;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  const panel = $("depth-panel");
  panel.hidden = false;
  const target = $("depth-image");
  target.width = image.width;
  target.height = image.height;
  const context = target.getContext("2d");
  const pixels = context.createImageData(image.width, image.height);
  const rgb = [0, 0, 0];
  const span = hi > lo ? hi - lo : 1;
  for (let k = 0; k < z.length; k++) {
    if (Number.isFinite(z[k])) ramp((z[k] - lo) / span, rgb, 0);
    else rgb[0] = rgb[1] = rgb[2] = 0.12;
    pixels.data[4 * k] = 255 * rgb[0];
    pixels.data[4 * k + 1] = 255 * rgb[1];
    pixels.data[4 * k + 2] = 255 * rgb[2];
    pixels.data[4 * k + 3] = 255;
  }
  context.putImageData(pixels, 0, 0);
  const units = image.header.units ?? "m";
  $("depth-info").textContent = `${image.width}×${image.height}, ${valid.toLocaleString()} valid pixels, ${image.header.kind ?? "depth"} in ${units}`;
  $("depth-info").dataset.valid = String(valid);
  colorBar(valid ? { mode: image.header.kind ?? "depth", lo, hi } : null, units);
  target.onmousemove = (event) => {
    const rect = target.getBoundingClientRect();
    const u = Math.floor(((event.clientX - rect.left) / rect.width) * image.width);
    const v = Math.floor(((event.clientY - rect.top) / rect.height) * image.height);
    if (u < 0 || v < 0 || u >= image.width || v >= image.height) return;
    const value = z[v * image.width + u];
    const readout = $("depth-readout");
    readout.dataset.u = String(u);
    readout.dataset.v = String(v);
    readout.dataset.value = String(value);
    readout.textContent = `u ${u}, v ${v}: ${Number.isFinite(value) ? value.toFixed(4) + " " + units : "no return (NaN)"}`;
  };
}

function colorBar(scale, units = "m") {
  const bar = $("colorbar");
  if (!scale) { bar.hidden = true; return; }
  bar.hidden = false;
  const strip = $("colorbar-strip");
  const context = strip.getContext("2d");
  const rgb = [0, 0, 0];
  for (let x = 0; x < strip.width; x++) {
    ramp(x / (strip.width - 1), rgb, 0);
    context.fillStyle = `rgb(${255 * rgb[0]},${255 * rgb[1]},${255 * rgb[2]})`;
    context.fillRect(x, 0, 1, strip.height);
  }
  const unit = scale.mode === "range" || scale.mode === "depth" || scale.mode === "range_image" ? ` ${units}` : "";
  $("colorbar-label").textContent = scale.mode === "return" ? "return number (colours by category)" : `${scale.mode}: ${fmt(scale.lo)} … ${fmt(scale.hi)}${unit}`;
}

const fmt = (v) => (Math.abs(v) >= 100 ? v.toFixed(0) : v.toFixed(2));

// ------------------------------------------------------------------------------ forms

async function fillForms() {
  const scenes = (await api.json("/v1/scenes")).scenes;
  const select = $("scene");
  select.replaceChildren();
  for (const name of BUILTIN) select.add(new Option(`${name} (generated)`, name));
  for (const s of scenes) select.add(new Option(`${s.name} — ${s.stats.triangles.toLocaleString()} triangles`, s.id));
  state.sensors = (await api.json("/v1/sensors")).sensors;
  const sensors = $("sensor");
  sensors.replaceChildren();
  for (const s of state.sensors) sensors.add(new Option(`${s.name} (${s.type})`, s.name));
  sensors.add(new Option("inline config (paste JSON below)", "(inline)"));
}

async function upload() {
  const file = $("upload").files[0];
  if (!file) return;
  clearError();
  status(`uploading ${file.name}…`);
  const form = new FormData();
  form.append("file", file, file.name);
  const record = await (await api.fetch("/v1/scenes", { method: "POST", body: form })).json();
  await fillForms();
  $("scene").value = record.id;
  status(`stored ${record.name}`, "done");
}

async function presetIntoEditor() {
  const name = $("sensor").value;
  if (name === "(inline)") return;
  const preset = await api.json(`/v1/sensors/${encodeURIComponent(name)}`);
  $("config").value = JSON.stringify(preset.config, null, 1);
  $("sensor").value = "(inline)";
}

function bindForms() {
  const guard = (f) => () => f().catch(showError);
  $("scan").onclick = guard(scan);
  $("depth").onclick = guard(depth);
  $("upload").onchange = guard(upload);
  $("edit-preset").onclick = guard(presetIntoEditor);
  $("color-by").onchange = () => {
    if (state.cloud) { state.cloud.paint($("color-by").value); colorBar(state.cloud.scale); }
  };
  for (const id of POSE_INPUTS) $(id).onchange = placeMarker;
  $("show-mesh").onchange = () => { meshGroup.visible = $("show-mesh").checked; };
  $("depth-close").onclick = () => { $("depth-panel").hidden = true; };
  $("show-rays").onchange = () => {
    const rays = cloudGroup.getObjectByName("rays");
    if (rays) rays.visible = $("show-rays").checked;
    else if (state.cloud && $("show-rays").checked) drawRays(state.cloud);
  };
}

/** Looks at `box` from behind and above (-x, -y, +z), at most `reach` metres away. */
function frameView(box, reach = Infinity) {
  if (box.isEmpty()) return;
  const center = box.getCenter(new THREE.Vector3());
  const size = Math.min(box.getSize(new THREE.Vector3()).length(), reach);
  controls.target.copy(marker.visible && marker.position.lengthSq() > 0 ? marker.position : center);
  camera.position.copy(controls.target).add(new THREE.Vector3(-0.5 * size, -0.12 * size, 0.3 * size));
  camera.far = Math.max(5000, 4 * size);
  camera.updateProjectionMatrix();
}

/** ?camera=x,y,z,tx,ty,tz (world metres): the camera's position and the point it looks at. */
function cameraFromLink() {
  const text = params.get("camera");
  if (!text) return false;
  const v = text.split(",").map(Number);
  if (v.length !== 6 || v.some((x) => !Number.isFinite(x))) {
    throw new ApiError(0, { error: "invalid_link", detail: `camera must be x,y,z,tx,ty,tz, got ${JSON.stringify(text)}`, field: "camera" });
  }
  const o = state.origin;
  camera.position.set(v[0] - o[0], v[1] - o[1], v[2] - o[2]);
  controls.target.set(v[3] - o[0], v[4] - o[1], v[5] - o[2]);
  camera.updateProjectionMatrix();
  return true;
}

// ------------------------------------------------------------------------------ start

async function startService() {
  bindForms();
  status("loading presets and scenes…");
  await fillForms();
  const scene = params.get("scene");
  const sensor = params.get("sensor");
  const pose = params.get("pose");
  if (pose) writePose(parsePoseParam(pose));
  if (params.has("seed")) $("seed").value = params.get("seed");
  if (params.get("ideal") === "1") $("ideal").checked = true;
  if (sensor) $("sensor").value = sensor;
  if (scene) {
    if (![...$("scene").options].some((o) => o.value === scene)) $("scene").add(new Option(scene, scene));
    $("scene").value = scene;
  }
  if (scene && sensor && pose) {
    if (![...$("sensor").options].some((o) => o.value === sensor)) $("sensor").add(new Option(sensor, sensor));
    $("sensor").value = sensor;
    await ensureScene();
    if (!cameraFromLink()) frameView(new THREE.Box3().setFromObject(meshGroup), 60);
    await (params.get("mode") === "depth" ? depth() : scan());
  } else {
    status("ready: pick a scene, a sensor and a pose, then Scan", "ready");
  }
}

async function startLocal() {
  document.body.classList.add("local");
  bindForms();
  const info = await (await fetch("/viewer/local/info")).json();
  $("local-name").textContent = info.name;
  let box = new THREE.Box3();
  if (info.mesh) box = await loadMesh("/viewer/local/mesh");
  if (info.kind === "image") {
    const response = await api.fetch("/viewer/local/image");
    showImage(decodeExr(await response.arrayBuffer()));
  } else {
    marker.visible = false;
    const response = await api.fetch("/viewer/local/cloud");
    const cloud = await streamCloud(response.body);
    if (box.isEmpty()) { cloud.geometry.computeBoundingBox(); box = cloud.geometry.boundingBox; }
  }
  if (!cameraFromLink()) frameView(box);
  status(`showing ${info.name}`, "done");
}

(params.get("local") ? startLocal() : startService()).catch(showError);
