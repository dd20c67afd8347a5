#!/usr/bin/env bash
# Smoke test of the docker image with podman (see shared/notes/containers.md for why each step):
# a local Debian bookworm base from debootstrap, runc, explicit ulimits, storage in a temporary
# folder, host networking with the server on 127.0.0.1 and a free port. Builds the image, starts a
# container with the API key on, waits for /healthz, uploads a small mesh, runs one scan, checks
# the answers; then runs docker/compose.yaml with podman-compose (the key on, a scene kept on the
# named volume across down and up), then docker/compose.cluster.yaml (a Dask scheduler, two workers
# and a job run against them, then run again to find every file complete), and removes everything
# it made (containers, images, volumes, storage, overlay mounts).
#
#   sudo bash docker/smoke.sh            (run as root from anywhere in the checkout)
#
# SENSORSIM_SMOKE_CACHE=DIR keeps the debootstrap base as DIR/bookworm-python.tar between runs
# (the only thing kept; the default keeps nothing).
set -euo pipefail
cd "$(dirname "$0")/.."

started=$(date +%s)
step_start=$started
step() {  # prints the time the previous step took, then names the next
  local now; now=$(date +%s)
  [ -n "${current_step:-}" ] && printf 'smoke: %-28s %4ss\n' "$current_step" "$((now - step_start))"
  current_step="$1"; step_start=$now
}

[ "$(id -u)" = 0 ] || { echo "smoke: run as root (podman storage, chroot, debootstrap)" >&2; exit 2; }

W=$(mktemp -d)
NAME="sensorsim-smoke-$$"
IMAGE="localhost/sensorsim:smoke-$$"
BASE="localhost/bookworm-python:smoke-$$"

cleanup() {
  local code=$?
  set +e
  if command -v podman >/dev/null 2>&1 && [ -f "$W/storage.conf" ]; then
    export CONTAINERS_STORAGE_CONF=$W/storage.conf CONTAINERS_CONF=$W/containers.conf
    podman rm -f -t 5 "$NAME" >/dev/null 2>&1
    for project in "sensorsim-smoke-$$" "sensorsim-smoke-cluster-$$"; do
      podman ps -aq --filter "label=io.podman.compose.project=$project" | xargs -r podman rm -f -t 5 >/dev/null 2>&1
    done
    podman rmi -f "$IMAGE" "$BASE" localhost/sensorsim:latest >/dev/null 2>&1
  fi
  # overlay (and any other) mounts under the temporary folder, deepest first
  findmnt -rn -o TARGET 2>/dev/null | grep -F "$W" | sort -r | while read -r mount; do umount -l "$mount"; done
  rm -rf "$W"
  [ -d "$W" ] && echo "smoke: could not remove $W" >&2
  printf 'smoke: total %ss, exit %s\n' "$(( $(date +%s) - started ))" "$code"
  exit "$code"
}
trap cleanup EXIT

step "tools"
missing=""
for tool in podman buildah runc debootstrap curl; do command -v "$tool" >/dev/null 2>&1 || missing="$missing $tool"; done
if [ -n "$missing" ]; then
  echo "smoke: installing$missing"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq podman buildah runc debootstrap curl >/dev/null
fi

printf '[storage]\ndriver="overlay"\ngraphroot="%s/s"\nrunroot="%s/r"\n' "$W" "$W" > "$W/storage.conf"
nofile=$(ulimit -Hn)
printf '[containers]\ndefault_ulimits=["nofile=%s:%s","nproc=4096:4096"]\n[engine]\nruntime="runc"\n' \
  "$nofile" "$nofile" > "$W/containers.conf"
export CONTAINERS_STORAGE_CONF=$W/storage.conf CONTAINERS_CONF=$W/containers.conf

step "base image"
cache="${SENSORSIM_SMOKE_CACHE:-}"
if [ -n "$cache" ] && [ -f "$cache/bookworm-python.tar" ]; then
  podman import - "$BASE" < "$cache/bookworm-python.tar" >/dev/null
else
  debootstrap --variant=minbase --include=python3,python3-venv,python3-pip,ca-certificates \
    bookworm "$W/root" >"$W/debootstrap.log" 2>&1 || { tail -20 "$W/debootstrap.log"; exit 1; }
  # CI only: the build host's extra CA certificates, so that pip inside the build reaches the index
  cp /usr/local/share/ca-certificates/*.crt "$W/root/usr/local/share/ca-certificates/" 2>/dev/null || true
  env -i PATH=/usr/sbin:/usr/bin:/bin chroot "$W/root" update-ca-certificates >/dev/null
  rm -rf "$W"/root/var/cache/apt/archives/*.deb "$W"/root/var/lib/apt/lists/*
  tar -C "$W/root" --numeric-owner -cf "$W/base.tar" .
  rm -rf "$W/root"
  podman import - "$BASE" < "$W/base.tar" >/dev/null
  if [ -n "$cache" ]; then mkdir -p "$cache" && mv "$W/base.tar" "$cache/bookworm-python.tar"; else rm -f "$W/base.tar"; fi
fi

step "image build"
podman build --isolation=chroot --build-arg BASE_IMAGE="$BASE" -f docker/Dockerfile -t "$IMAGE" . \
  >"$W/build.log" 2>&1 || { tail -40 "$W/build.log"; exit 1; }

step "container start"
PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
KEY="smoke-$(od -An -N12 -tx1 /dev/urandom | tr -d ' \n')"
URL="http://127.0.0.1:$PORT"
podman run -d --name "$NAME" --network=host \
  -e SENSORSIM_HOST=127.0.0.1 -e SENSORSIM_PORT="$PORT" -e SENSORSIM_API_KEY="$KEY" "$IMAGE" >/dev/null
c() { curl -sS --noproxy '*' --max-time 60 "$@"; }
for _ in $(seq 1 120); do
  if c -o /dev/null "$URL/healthz" 2>/dev/null; then break; fi
  if [ "$(podman inspect -f '{{.State.Running}}' "$NAME")" != "true" ]; then podman logs "$NAME" | tail -20; exit 1; fi
  sleep 0.5
done
[ "$(c "$URL/healthz")" = '{"status":"ok"}' ] || { echo "smoke: /healthz did not answer"; podman logs "$NAME" | tail -20; exit 1; }
podman healthcheck run "$NAME" >/dev/null 2>&1 && echo "smoke: HEALTHCHECK healthy" \
  || echo "smoke: HEALTHCHECK could not be run here (podman healthcheck needs systemd timers); /healthz answered"

step "upload and scan"
printf 'v -10 -10 -10\nv -10 -10 10\nv -10 10 -10\nv -10 10 10\nv 10 -10 -10\nv 10 -10 10\nv 10 10 -10\nv 10 10 10\n' > "$W/room.obj"
printf 'f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n' >> "$W/room.obj"
status=$(c -o /dev/null -w '%{http_code}' "$URL/v1/scenes")
[ "$status" = 401 ] || { echo "smoke: /v1 without the key answered $status, not 401"; exit 1; }
c -H "X-API-Key: $KEY" -F "file=@$W/room.obj" "$URL/v1/scenes" > "$W/scene.json"
SCENE=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["id"])' "$W/scene.json")
echo "smoke: scene $SCENE"
# an inline 16-channel sensor (presets need not be packaged for this check)
cat > "$W/scan.json" <<'JSON'
{"sensor": {"type": "spinning_lidar", "name": "smoke16", "rotation_hz": 10.0, "columns_per_rotation": 900,
            "range_min_m": 0.3, "range_max_m": 100.0,
            "channels": [{"elevation_deg": -15}, {"elevation_deg": -13}, {"elevation_deg": -11}, {"elevation_deg": -9},
                         {"elevation_deg": -7}, {"elevation_deg": -5}, {"elevation_deg": -3}, {"elevation_deg": -1},
                         {"elevation_deg": 1}, {"elevation_deg": 3}, {"elevation_deg": 5}, {"elevation_deg": 7},
                         {"elevation_deg": 9}, {"elevation_deg": 11}, {"elevation_deg": 13}, {"elevation_deg": 15}]},
 "pose": {"position": [0, 0, 0], "orientation": [0, 0, 0, 1]}, "format": "frames"}
JSON
c -H "X-API-Key: $KEY" -H 'Content-Type: application/json' --data-binary "@$W/scan.json" \
  -o "$W/scan.bin" "$URL/v1/scenes/$SCENE/scan"
python3 - "$W/scan.bin" <<'PY'
import json, struct, sys
data = open(sys.argv[1], "rb").read()
offset, kinds, end = 0, [], None
while offset < len(data):
    kind, length = struct.unpack_from("<cI", data, offset)
    payload = data[offset + 5: offset + 5 + length]
    offset += 5 + length
    kinds.append(kind)
    if kind == b"Z":
        end = json.loads(payload)
    if kind == b"E":
        sys.exit(f"smoke: the scan ended with an error: {payload.decode()}")
if end is None or end["points"] != 16 * 900:
    sys.exit(f"smoke: unexpected scan end {end} (frames {kinds[:5]}...)")
print(f"smoke: scan ok, {end['points']} points in {kinds.count(b'D')} data frames, {len(data)} bytes")
PY
presets=$(c -H "X-API-Key: $KEY" "$URL/v1/sensors" | python3 -c 'import json, sys; print(len(json.load(sys.stdin)["sensors"]))')
echo "smoke: $presets sensor presets in the image"
podman rm -f -t 5 "$NAME" >/dev/null

step "compose"
# docker/compose.yaml as it ships, run by podman-compose (PyPI) on the image built above, with two
# changes this host needs (see shared notes): host networking on a free loopback port instead of
# the port mapping, and the image already built. Checks the key, then that a scene uploaded
# before `down` is still there after `up` again: it lives on the named volume.
python3 -m venv "$W/compose-venv" && "$W/compose-venv/bin/pip" install --quiet "podman-compose==1.6.0"
PROJECT="sensorsim-smoke-$$"
podman tag "$IMAGE" localhost/sensorsim:latest
CPORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$W/compose-venv/bin/python" - docker/compose.yaml "$W/compose.yaml" "$CPORT" <<'PY'
import sys, yaml
with open(sys.argv[1]) as f:
    spec = yaml.safe_load(f)
service = spec["services"]["sensorsim"]
service.pop("ports")
service.pop("build")
service["network_mode"] = "host"
service["image"] = "localhost/sensorsim:latest"
service["environment"].update({"SENSORSIM_HOST": "127.0.0.1", "SENSORSIM_PORT": sys.argv[3]})
with open(sys.argv[2], "w") as f:
    yaml.safe_dump(spec, f)
PY
compose() { SENSORSIM_API_KEY="$KEY" "$W/compose-venv/bin/podman-compose" -p "$PROJECT" -f "$W/compose.yaml" "$@" >>"$W/compose.log" 2>&1; }
CURL="http://127.0.0.1:$CPORT"
wait_up() {
  for _ in $(seq 1 120); do c -f -o /dev/null "$CURL/healthz" 2>/dev/null && return 0; sleep 0.5; done
  echo "smoke: the compose service did not answer /healthz"; tail -20 "$W/compose.log"; return 1
}
compose up -d || { tail -20 "$W/compose.log"; exit 1; }
wait_up
status=$(c -o /dev/null -w '%{http_code}' "$CURL/v1/scenes")
[ "$status" = 401 ] || { echo "smoke: compose /v1 without the key answered $status, not 401"; exit 1; }
status=$(c -H "X-API-Key: $KEY" -F "file=@$W/room.obj" -o "$W/compose-scene.json" -w '%{http_code}' "$CURL/v1/scenes")
[ "$status" = 201 ] || { echo "smoke: compose upload answered $status: $(head -c 300 "$W/compose-scene.json")"; exit 1; }
KEPT=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["id"])' "$W/compose-scene.json")
compose down
compose up -d || { tail -20 "$W/compose.log"; exit 1; }
wait_up
c -H "X-API-Key: $KEY" "$CURL/v1/scenes" | python3 -c '
import json, sys
ids = [scene["id"] for scene in json.load(sys.stdin)["scenes"]]
sys.exit(0 if sys.argv[1] in ids else f"smoke: scene {sys.argv[1]} is gone after compose down and up: {ids}")' "$KEPT"
echo "smoke: compose up with the key on; scene $KEPT kept on the named volume across down and up"
compose down -v

step "compose cluster"
# docker/compose.cluster.yaml as it ships, with the same host changes: host networking (the
# scheduler on a free loopback port, the workers and the job pointed at it), the image built
# above, the example jobs from this checkout. The street demo job runs on the scheduler and its
# two workers; run again, it keeps every file: each one's sha256 matches its manifest.
CLUSTER_PROJECT="sensorsim-smoke-cluster-$$"
SPORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$W/compose-venv/bin/python" - docker/compose.cluster.yaml "$W/compose.cluster.yaml" "$SPORT" "$PWD/configs/jobs" <<'PY'
import sys, yaml
with open(sys.argv[1]) as f:
    spec = yaml.safe_load(f)
scheduler = f"tcp://127.0.0.1:{sys.argv[3]}"
for name, service in spec["services"].items():
    service.pop("ports", None)
    service.pop("build", None)
    service["network_mode"] = "host"
    service["image"] = "localhost/sensorsim:latest"
    command = [scheduler if part == "tcp://scheduler:8786" else part for part in service["command"]]
    if name == "scheduler":
        command = ["scheduler", "--host", "127.0.0.1", "--port", sys.argv[3], "--dashboard-address", "127.0.0.1:0"]
    elif name.startswith("worker"):
        command += ["--host", "127.0.0.1"]
    service["command"] = command
    service["volumes"] = [sys.argv[4] + ":/jobs:ro" if v.endswith(":/jobs:ro") else v for v in service["volumes"]]
with open(sys.argv[2], "w") as f:
    yaml.safe_dump(spec, f)
PY
ccompose() { "$W/compose-venv/bin/podman-compose" -p "$CLUSTER_PROJECT" -f "$W/compose.cluster.yaml" "$@"; }
ccompose up -d scheduler worker-1 worker-2 >>"$W/compose-cluster.log" 2>&1 || { tail -20 "$W/compose-cluster.log"; exit 1; }
# both workers joined before the job starts (else the first of them could do every frame)
podman run --rm --network=host --entrypoint python3 localhost/sensorsim:latest -c '
import sys
from distributed import Client
with Client(sys.argv[1], timeout=60) as client:
    client.wait_for_workers(2, timeout=120)' "tcp://127.0.0.1:$SPORT" >>"$W/compose-cluster.log" 2>&1 \
  || { echo "smoke: the two workers did not join the scheduler"; tail -20 "$W/compose-cluster.log"; exit 1; }
if ! ccompose run --rm job >"$W/job-1.log" 2>&1 || ! grep -q "wrote 10 files" "$W/job-1.log" \
  || ! grep -q "^cluster tcp://127.0.0.1:$SPORT: 2 workers" "$W/job-1.log"; then
  echo "smoke: the cluster job did not write its 10 files on 2 workers"; tail -20 "$W/job-1.log"; tail -20 "$W/compose-cluster.log"; exit 1
fi
if ! ccompose run --rm job >"$W/job-2.log" 2>&1 || ! grep -q "wrote 0 files .*; 10 found complete" "$W/job-2.log"; then
  echo "smoke: the rerun on the cluster did not find its 10 files complete"; tail -20 "$W/job-2.log"; exit 1
fi
grep -h "^cluster \|^wrote " "$W/job-1.log" "$W/job-2.log" | sed 's/^/smoke: /'
ccompose down -v >>"$W/compose-cluster.log" 2>&1

step "done"
