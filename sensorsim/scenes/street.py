"""A procedural street canyon: road, curbs, sidewalks, buildings, cars, street lights and trees.

The street runs along x from -100 m to +100 m; y = 0 is its centre line and z is up.

- Ground: one finely tessellated sheet over x in [-100, 100], y in [-30, 30]: a crowned road
  (|y| < 6 m), vertical curbs 15 cm high at |y| = 6 m, sidewalks (6..10 m) sloping 2% towards the
  road, then flat lots. The curb faces are rows of the same grid (two vertex rows at the same y),
  so the sheet has no cracks or T-junctions.
- Buildings on both sides from |y| = 10..11.5 m back: closed boxes with facades tessellated into
  square-ish cells, some with a set-back upper tier, some with a gable roof. Foundations reach
  0.5 m below ground, tiers and roofs are sunk into what they stand on, and neighbours keep a gap:
  no coplanar overlapping faces.
- Cars parked along both curbs and a few in the lanes (body, cabin and four wheels), street lights
  (pole, arm, lamp) and trees (trunk with a jittered icosphere crown or a cone) on the sidewalks.

Every solid is closed and consistently wound; the ground is an open sheet. The layout depends only
on ``seed``; ``triangles_target`` sets how finely the ground and the facades are tessellated
(and, below 60k, lower-polygon wheels, poles and crowns). The detail that does not scale (cars,
poles, trees, roofs, one cell per building face, a one-cell ground) is about 9k triangles, so
targets below about 12k come out above the target.
"""

from __future__ import annotations

import numpy as np

from sensorsim.scenes import primitives as P
from sensorsim.scenes.procedural import MeshAssembly, ProceduralMesh

HALF_LENGTH = 100.0  # m, the street runs from x = -100 to +100
GROUND_HALF_WIDTH = 30.0  # m, the ground sheet covers |y| <= 30
ROAD_HALF_WIDTH = 6.0
CURB_HEIGHT = 0.15
SIDEWALK_WIDTH = 4.0
ROAD_CROWN = 0.08  # m, how much higher the centre line is than the gutters
SIDEWALK_SLOPE = 0.02
FOUNDATION_DEPTH = 0.5  # m below ground that building boxes start at
GROUND_SHARE = 0.4  # of the triangles left after the fixed detail; the rest goes to buildings
HIGH_DETAIL_FROM = 60_000  # triangles_target from which wheels, poles and crowns get more sides

FRONTAGE = ROAD_HALF_WIDTH + SIDEWALK_WIDTH
LOT_HEIGHT = CURB_HEIGHT + SIDEWALK_SLOPE * SIDEWALK_WIDTH


def ground_height(y) -> np.ndarray:
    """Ground z at lateral position y away from the curb lines (at |y| = 6 the road side, z = 0)."""
    y = np.abs(np.asarray(y, dtype=np.float64))
    road = ROAD_CROWN * (1.0 - (y / ROAD_HALF_WIDTH) ** 2)
    sidewalk = CURB_HEIGHT + SIDEWALK_SLOPE * np.minimum(y - ROAD_HALF_WIDTH, SIDEWALK_WIDTH)
    return np.where(y <= ROAD_HALF_WIDTH, road, sidewalk)


def street(triangles_target: int = 300_000, seed: int = 0) -> ProceduralMesh:
    """A ~200 m street canyon of about ``triangles_target`` triangles (see the module docstring).

    Deterministic for a given ``(triangles_target, seed)``. The sensor pose it suggests is a
    roof-mounted LiDAR (1.9 m above the road) in the right-hand lane at x = 0, looking down +x.
    """
    if triangles_target < 1:
        raise ValueError(f"triangles_target must be positive, got {triangles_target!r}")
    rng = np.random.default_rng(seed)
    high = triangles_target >= HIGH_DETAIL_FROM
    sensor_lane_y = -2.2
    buildings = _building_layout(rng)
    fixed = MeshAssembly()
    _add_roofs(fixed, buildings)
    _add_cars(fixed, rng, high, sensor_lane_y)
    pole_x = _add_street_lights(fixed, rng, high)
    _add_trees(fixed, rng, high, pole_x)

    remaining = max(0, triangles_target - fixed.triangle_count)
    boxes = np.array([box for b in buildings for box in b["boxes"]])  # (B, 2, 3) lo, hi
    extents = boxes[:, 1] - boxes[:, 0]
    ground_cell = _cell_for(lambda c: _ground_triangles(c), GROUND_SHARE * remaining)
    facade_cell = _cell_for(lambda c: P.grid_box_triangles(extents, c), (1.0 - GROUND_SHARE) * remaining)

    scene = MeshAssembly()
    scene.add("ground", *_ground(ground_cell))
    for lo, hi in boxes:
        scene.add("buildings", *P.grid_box(lo, hi, facade_cell))
    scene.extend(fixed)
    origin = (0.0, sensor_lane_y, float(ground_height(sensor_lane_y)) + 1.9)
    look_at = (60.0, sensor_lane_y, 1.5)
    return scene.finish("street", origin, look_at)


def _cell_for(count, budget: float) -> float:
    """The cell size (m) whose triangle count ``count(cell)`` (non-increasing) is nearest ``budget``."""
    low, high = 0.02, 1000.0  # log-bisection: count(low) >= budget >= count(high) if reachable
    for _ in range(60):
        middle = np.sqrt(low * high)
        if count(middle) > budget:
            low = middle
        else:
            high = middle
    return low if abs(count(low) - budget) < abs(count(high) - budget) else high


def _ground_rows(cell: float) -> tuple[np.ndarray, np.ndarray]:
    """y and z of the ground's vertex rows, the curb rows doubled (top, then foot, or reverse)."""
    lot = GROUND_HALF_WIDTH - ROAD_HALF_WIDTH
    n_lot = int(P.box_segments(lot, cell))
    n_road = int(P.box_segments(2 * ROAD_HALF_WIDTH, cell))
    left = np.linspace(-GROUND_HALF_WIDTH, -ROAD_HALF_WIDTH, n_lot + 1)
    road = np.linspace(-ROAD_HALF_WIDTH, ROAD_HALF_WIDTH, n_road + 1)
    right = np.linspace(ROAD_HALF_WIDTH, GROUND_HALF_WIDTH, n_lot + 1)
    road_z = ROAD_CROWN * (1.0 - (road / ROAD_HALF_WIDTH) ** 2)
    road_z[[0, -1]] = 0.0  # the gutters, exactly
    y = np.concatenate([left, road, right])
    z = np.concatenate([ground_height(left), road_z, ground_height(right)])
    z[n_lot] = z[n_lot + n_road + 2] = CURB_HEIGHT  # the curb tops, exactly
    return y, z


def _ground_triangles(cell: float) -> int:
    n_x = int(P.box_segments(2 * HALF_LENGTH, cell))
    lot = int(P.box_segments(GROUND_HALF_WIDTH - ROAD_HALF_WIDTH, cell))
    road = int(P.box_segments(2 * ROAD_HALF_WIDTH, cell))
    return 2 * n_x * (2 * lot + road + 2)


def _ground(cell: float) -> tuple[np.ndarray, np.ndarray]:
    """The ground sheet: a grid over x and the rows of :func:`_ground_rows`, facing +z.

    The two doubled rows make the curbs: cells of zero width in y and 15 cm in z, vertical faces
    looking at the road.
    """
    y, z = _ground_rows(cell)
    x = np.linspace(-HALF_LENGTH, HALF_LENGTH, int(P.box_segments(2 * HALF_LENGTH, cell)) + 1)
    nx, ny = x.size, y.size
    vertices = np.column_stack([np.repeat(x, ny), np.tile(y, nx), np.tile(z, nx)])  # vertex (i, j) at i * ny + j
    i, j = np.meshgrid(np.arange(nx - 1), np.arange(ny - 1), indexing="ij")
    base = (i * ny + j).ravel()
    quads = np.column_stack([base, base + ny, base + ny + 1, base + 1])  # +x then +y: faces +z
    return vertices, P.quads_to_triangles(quads)


def _building_layout(rng: np.random.Generator) -> list[dict]:
    """Buildings on both sides: each a list of boxes ``[(lo, hi), ...]`` and an optional roof."""
    buildings = []
    for side in (-1.0, 1.0):
        x = -HALF_LENGTH + rng.uniform(0.0, 2.0)
        while True:
            width = rng.uniform(8.0, 24.0)
            if x + width > HALF_LENGTH:
                width = HALF_LENGTH - x
                if width < 6.0:
                    break
            front = FRONTAGE + rng.uniform(0.0, 1.5)
            depth = rng.uniform(10.0, 18.0)
            floors = int(rng.integers(2, 13))
            height = LOT_HEIGHT + 3.2 * floors + 0.4
            style = rng.choice(["flat", "setback", "gable"], p=[0.45, 0.3, 0.25])
            if style == "gable" and floors > 5:
                style = "flat"
            boxes = [_side_box(side, x, x + width, front, front + depth, -FOUNDATION_DEPTH, height)]
            roof = None
            if style == "setback":
                inset_front = rng.uniform(2.0, 4.0)
                inset_left, inset_right = rng.uniform(1.0, 3.0, size=2) * min(1.0, width / 12.0)
                tier = 3.2 * int(rng.integers(2, 6))
                boxes.append(
                    _side_box(
                        side,
                        x + inset_left,
                        x + width - inset_right,
                        front + inset_front,
                        front + depth - 1.0,
                        height - 0.3,  # sunk into the roof below: no coplanar faces
                        height + tier,
                    )
                )
            elif style == "gable":
                roof = {
                    "x": (x - 0.3, x + width + 0.3),
                    "y": (side * (front + depth / 2.0)),
                    "half_width": depth / 2.0 + 0.3,
                    "base": height - 0.2,
                    "rise": rng.uniform(2.0, 5.0),
                }
            buildings.append({"boxes": boxes, "roof": roof})
            x += width + rng.uniform(0.6, 4.0)
            if x > HALF_LENGTH - 6.0:
                break
    return buildings


def _side_box(side: float, x0: float, x1: float, near: float, far: float, z0: float, z1: float):
    """An axis-aligned box on the side of the street given by ``side`` (+1 left, -1 right)."""
    y0, y1 = sorted((side * near, side * far))
    return np.array([[x0, y0, z0], [x1, y1, z1]])


def _add_roofs(assembly: MeshAssembly, buildings: list[dict]) -> None:
    for building in buildings:
        roof = building["roof"]
        if roof is None:
            continue
        w = roof["half_width"]
        section = np.array([[-w, 0.0], [w, 0.0], [0.0, roof["rise"]]])  # (across, up), counter-clockwise
        x0, x1 = roof["x"]
        vertices, faces = P.extrude(section, x0, x1)
        assembly.add("roofs", P.placed(vertices, P.ACROSS_X, (0.0, roof["y"], roof["base"])), faces)


def _car(rng: np.random.Generator, high: bool) -> tuple[np.ndarray, np.ndarray]:
    """One car in its own frame: x forward, centred on the origin, wheels touching z = 0."""
    length = rng.uniform(3.9, 4.9)
    width = rng.uniform(1.7, 1.9)
    parts = MeshAssembly()
    parts.add("car", *P.grid_box([-length / 2, -width / 2, 0.3], [length / 2, width / 2, 1.05], 1e9))
    cabin = 0.5 * length
    back = -0.1 * length
    parts.add(
        "car",
        *P.grid_box(
            [back - cabin / 2, -width / 2 + 0.1, 1.0],
            [back + cabin / 2, width / 2 - 0.1, rng.uniform(1.45, 1.6)],
            1e9,
        ),
    )
    radius = 0.32
    wheel_polygon = P.regular_polygon(12 if high else 6, radius, -np.pi / 2)
    for wx in (length / 2 - 0.8, -length / 2 + 0.8):
        for wy in (width / 2 - 0.2, -width / 2 + 0.2 - 0.22):
            # Extruded along local z = world y from wy to wy + 0.22, a vertex at the bottom.
            vertices, faces = P.extrude(wheel_polygon, 0.0, 0.22)
            parts.add("car", P.placed(vertices, P.Z_TO_Y, (wx, wy, radius)), faces)
    return parts.arrays()


def _add_cars(assembly: MeshAssembly, rng: np.random.Generator, high: bool, sensor_lane_y: float) -> None:
    placements = []  # (x, y, heading)
    for side in (-1.0, 1.0):
        x = -HALF_LENGTH + rng.uniform(1.0, 4.0)
        while x < HALF_LENGTH - 6.0:
            if rng.uniform() < 0.65:
                heading = rng.uniform(-0.03, 0.03) + (0.0 if side < 0 else np.pi)  # with the traffic
                placements.append((x + 2.5, side * 4.95, heading))
                x += 5.0 + rng.uniform(1.0, 3.0)
            else:
                x += rng.uniform(3.0, 8.0)
        lane_y = side * 2.2
        taken: list[float] = []
        for _ in range(6):
            x = rng.uniform(-HALF_LENGTH + 5.0, HALF_LENGTH - 5.0)
            clear_of_sensor = lane_y != sensor_lane_y or abs(x) > 12.0
            if clear_of_sensor and all(abs(x - other) > 8.0 for other in taken):
                taken.append(x)
                placements.append((x, lane_y, 0.0 if side < 0 else np.pi))
    for x, y, heading in placements:
        vertices, faces = _car(rng, high)
        z = float(ground_height(y)) - 0.01  # the lowest wheel vertices sink 1 cm into the road
        assembly.add("cars", P.placed(vertices, P.yaw(heading), (x, y, z)), faces)


def _add_street_lights(assembly: MeshAssembly, rng: np.random.Generator, high: bool) -> dict:
    """Poles with an arm over the road and a lamp head; returns their x positions per side."""
    pole_x: dict[float, list[float]] = {}
    sides = 12 if high else 6
    for side, phase in ((-1.0, 0.0), (1.0, 12.5)):
        xs = np.arange(-HALF_LENGTH + 6.0 + phase, HALF_LENGTH - 5.0, 25.0) + rng.uniform(-1.0, 1.0)
        pole_x[side] = list(xs)
        y = side * (ROAD_HALF_WIDTH + 0.5)
        z0 = float(ground_height(y)) - 0.1
        for x in xs:
            height = rng.uniform(7.5, 8.5)
            vertices, faces = P.extrude(P.regular_polygon(sides, 0.09), z0, z0 + height)
            assembly.add("street lights", P.placed(vertices, None, (x, y, 0.0)), faces)
            reach = 1.8
            arm_near, arm_far = sorted((y, y - side * reach))
            top = z0 + height
            assembly.add(
                "street lights",
                *P.grid_box([x - 0.05, arm_near, top - 0.25], [x + 0.05, arm_far, top - 0.15], 1e9),
            )
            lamp_y = y - side * reach
            assembly.add(
                "street lights",
                *P.grid_box([x - 0.3, lamp_y - 0.15, top - 0.35], [x + 0.3, lamp_y + 0.15, top - 0.2], 1e9),
            )
    return pole_x


def _add_trees(assembly: MeshAssembly, rng: np.random.Generator, high: bool, pole_x: dict) -> None:
    """Trees on both sidewalks, kept clear of the street lights."""
    sphere_vertices, sphere_faces = P.icosphere(2 if high else 1)
    for side in (-1.0, 1.0):
        y = side * 7.6
        ground = float(ground_height(y))
        x = -HALF_LENGTH + rng.uniform(3.0, 8.0)
        while x < HALF_LENGTH - 3.0:
            if all(abs(x - p) > 3.0 for p in pole_x[side]):
                trunk_height = rng.uniform(2.5, 3.8)
                trunk_radius = rng.uniform(0.12, 0.22)
                trunk = P.regular_polygon(8 if high else 5, trunk_radius)
                vertices, faces = P.extrude(trunk, ground - 0.1, ground + trunk_height + 0.6)
                assembly.add("trees", P.placed(vertices, None, (x, y, 0.0)), faces)
                if rng.uniform() < 0.75:  # a deciduous crown: a lumpy, slightly flattened sphere
                    radius = rng.uniform(1.5, 2.1)
                    lumps = rng.uniform(0.88, 1.1, size=(sphere_vertices.shape[0], 1))
                    crown = sphere_vertices * lumps * np.array([radius, radius, 0.85 * radius])
                    centre = (x, y, ground + trunk_height + 0.75 * radius)
                    assembly.add("trees", P.placed(crown, None, centre), sphere_faces)
                else:  # a conifer
                    radius = rng.uniform(1.2, 1.8)
                    vertices, faces = P.cone(16 if high else 7, radius, 0.0, rng.uniform(4.0, 6.5))
                    base = (x, y, ground + 0.6 * trunk_height)
                    assembly.add("trees", P.placed(vertices, None, base), faces)
            x += rng.uniform(9.0, 14.0)
