"""``sensorsim view FILE``: shows a point cloud (.pcd .ply .las .npz .npy) or a depth / range
image (.exr) in the web viewer, over a scene's mesh with ``--scene``. The file is read first (a
bad file is one error line, exit 2), then a local server on a free port serves the viewer and
the file; its address is printed, and opened in the browser unless ``--no-browser``. Ctrl-C stops it.
"""

from __future__ import annotations

import argparse
import socket
import threading
import webbrowser
from pathlib import Path

from sensorsim.commands.arguments import positive_int
from sensorsim.errors import InvalidInputError
from sensorsim.viewer.glb import DEFAULT_MAX_TRIANGLES
from sensorsim.viewer.local_files import CLOUD_EXTENSIONS, IMAGE_EXTENSIONS, kind_of, read_cloud, read_image
from sensorsim.viewer.scene_mesh import mesh_file_glb


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "file", metavar="FILE", help=f"a point cloud or image: {' '.join(CLOUD_EXTENSIONS + IMAGE_EXTENSIONS)}"
    )
    parser.add_argument("--scene", metavar="MESH", default=None, help="a mesh file (or builtin:street) drawn beneath")
    parser.add_argument("--host", default="127.0.0.1", help="address to serve on (default 127.0.0.1)")
    parser.add_argument("--port", type=int, default=0, help="TCP port (default 0: a free one)")
    parser.add_argument(
        "--max-triangles",
        type=positive_int,
        default=DEFAULT_MAX_TRIANGLES,
        help=f"the scene's mesh is decimated beyond this many triangles (default {DEFAULT_MAX_TRIANGLES:,})",
    )
    parser.add_argument("--no-browser", action="store_true", help="print the address only (do not open a browser)")


def _listening_socket(host: str, port: int) -> socket.socket:
    if not 0 <= port <= 65535:
        raise InvalidInputError("--port", f"must be 0..65535, got {port}")
    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)
        family, kind, proto, _, address = infos[0]
        listener = socket.socket(family, kind, proto)
        listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        listener.bind(address)
    except OSError as error:
        raise InvalidInputError("--host", f"cannot listen on {host}:{port}: {error.strerror or error}") from None
    listener.listen(64)
    return listener


def run(args: argparse.Namespace) -> int:
    import uvicorn

    from sensorsim.api.routes.viewer import LocalFile, local_viewer_app

    path = Path(args.file)
    kind = kind_of(path, key="FILE")
    name = path.name
    shown = LocalFile(
        name=name,
        cloud=read_cloud(path, key="FILE") if kind == "cloud" else None,
        image=read_image(path, key="FILE") if kind == "image" else None,
        mesh_glb=None,
    )
    if args.scene is not None:
        if not args.scene.startswith("builtin:") and not Path(args.scene).is_file():
            raise InvalidInputError("--scene", f"no such mesh file: {args.scene}")
        shown = LocalFile(name, shown.cloud, shown.image, mesh_file_glb(args.scene, max_triangles=args.max_triangles))
    listener = _listening_socket(args.host, args.port)
    host, port = listener.getsockname()[:2]
    shown_host = f"[{host}]" if ":" in host else host
    url = f"http://{shown_host}:{port}/viewer?local=1"
    print(f"sensorsim view: {name} at {url}  (Ctrl-C stops)", flush=True)
    if not args.no_browser:
        threading.Timer(0.5, webbrowser.open, (url,)).start()
    server = uvicorn.Server(uvicorn.Config(local_viewer_app(shown), log_level="warning", access_log=False))
    server.run(sockets=[listener])
    return 0
