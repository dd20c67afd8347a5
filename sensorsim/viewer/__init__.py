"""The web viewer: its page and bundle (``static/``, built from ``viewer/`` at the repository's
top with npm and committed), the display mesh it draws (:mod:`sensorsim.viewer.glb`), and the
readers of local files that ``sensorsim view`` shows (:mod:`sensorsim.viewer.local_files`).

The HTTP side is in ``sensorsim.api.routes.viewer``; nothing here imports the API.
"""

from pathlib import Path

#: index.html, viewer.css, viewer.js (the bundle) and three.js's license
STATIC_DIR = Path(__file__).parent / "static"
