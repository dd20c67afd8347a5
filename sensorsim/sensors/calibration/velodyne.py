"""A Velodyne calibration in the ROS driver's db.yaml form (velodyne_pointcloud) as a spinning LiDAR.

The file holds ``num_lasers``, ``distance_resolution`` and one entry per laser in ``lasers``. The
geometry is the driver's (velodyne_pointcloud ``RawData::unpack``): for a laser fired at head
azimuth ``a`` (Velodyne's, clockwise from forward) with corrected distance ``d``, the beam
azimuth is ``b = a - rot_correction`` and, with ``vert_correction`` the elevation ``v``,
``vert_offset_correction`` ``o_v`` and ``horiz_offset_correction`` ``o_h`` (metres), the point
in ROS axes is

    x = (d cos v - o_v sin v) cos b + o_h sin b
    y = -(d cos v - o_v sin v) sin b + o_h cos b
    z = d sin v + o_v cos v

which is ``origin + d * direction`` with direction ``(cos v cos b, -cos v sin b, sin v)`` and an
origin ``Rz(-b) (-o_v sin v, o_h, o_v cos v)`` that is perpendicular to the beam: the range the
driver reports counts from it. So in sensorsim's terms a laser's ``azimuth_offset_deg`` is
``+rot_correction`` (the driver subtracts it from a clockwise angle), its ``elevation_deg`` is
``vert_correction``, and its ``origin_m`` is that origin at head angle 0.

The model is not in the file; it is told by the laser count (and for 32 lasers by the lowest
elevation: the HDL-32E reaches -30.67 degrees, the VLP-32C -25): its firing timing then follows
the user manuals. VLP-16: laser ``n`` fires ``n * 2.304`` us into a 55.296 us sequence; VLP-32C:
the lasers fire in pairs, ``(n // 2) * 2.304`` us into 55.296 us (as the driver's timing table
has both); HDL-32E: ``n * 1.152`` us into 46.08 us (the manual's sequence; the driver's table
pairs them like the VLP-32C's); HDL-64E: no timing (the driver has none: a block's lasers share
its time). A rotation holds the whole firing cycles that fit at the preset's rate.

Not read: ``dist_correction`` (the driver adds it to the raw distance; a simulated distance is
the corrected one already), the HDL-64E's two-point correction (``dist_correction_x``,
``dist_correction_y``, which bends near points off the beam), ``focal_distance``,
``focal_slope``, ``min_intensity``, ``max_intensity`` (intensity) and ``laser_ring`` (sensorsim
numbers rings by elevation, as the driver does). Ranges, noise and physics come from the model's preset.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from sensorsim.sensors.calibration.document import Calibration, Reader


@dataclass(frozen=True)
class VelodyneModel:
    """One head's firing timing and the preset that gives its other keys.

    name : the model. preset : its preset. cycle_us : one firing cycle (None: the preset's columns).
    slot_us : the time between two firings. lasers_per_firing : how many fire together.
    range_max_m : a datasheet range when the preset is another model's (None: the preset's).
    """

    name: str
    preset: str
    cycle_us: float | None
    slot_us: float
    lasers_per_firing: int
    range_max_m: float | None = None

    def firing_offset_us(self, laser: int) -> float | None:
        if self.cycle_us is None:
            return None
        return (laser // self.lasers_per_firing) * self.slot_us


VLP16 = VelodyneModel("VLP-16", "velodyne_vlp16", 55.296, 2.304, 1)
# No VLP-32C preset: the VLP-16's keys, with the VLP-32C datasheet's 200 m.
VLP32C = VelodyneModel("VLP-32C", "velodyne_vlp16", 55.296, 2.304, 2, range_max_m=200.0)
HDL32E = VelodyneModel("HDL-32E", "velodyne_hdl32e", 46.08, 1.152, 1)
HDL64E = VelodyneModel("HDL-64E", "velodyne_hdl64e", None, 0.0, 1)

#: the HDL-32E's lowest beam is at -30.67 degrees, the VLP-32C's at -25: a 32-laser file whose
#: lowest elevation is below this is an HDL-32E
HDL32E_BELOW_DEG = -27.5

#: the preset rates (every Velodyne preset spins at 10 Hz)
ROTATION_HZ = 10.0

#: the per-laser keys the driver reads without a default
REQUIRED = ("laser_id", "rot_correction", "vert_correction", "dist_correction", "vert_offset_correction")


def is_velodyne(document: Mapping) -> bool:
    return "lasers" in document


def velodyne_model(count: int, elevations_deg: list[float], read: Reader) -> VelodyneModel:
    if count == 16:
        return VLP16
    if count == 32:
        return HDL32E if min(elevations_deg) < HDL32E_BELOW_DEG else VLP32C
    if count == 64:
        return HDL64E
    raise read.problem(
        "num_lasers",
        f"{count} lasers match no modelled head (16: VLP-16, 32: VLP-32C or HDL-32E, 64: HDL-64E)",
    )


def velodyne_calibration(document: Mapping, origin: str | None = None) -> Calibration:
    """The sensor config keys of a db.yaml calibration (see the module docstring)."""
    read = Reader(origin)
    count = read.integer(read.get(document, "num_lasers", "num_lasers"), "num_lasers")
    resolution = read.number(read.get(document, "distance_resolution", "distance_resolution"), "distance_resolution")
    if not resolution > 0.0:
        raise read.problem("distance_resolution", f"must be above 0 (metres), got {resolution!r}")
    lasers = read.get(document, "lasers", "lasers")
    if not isinstance(lasers, list) or not lasers:
        raise read.problem("lasers", f"must be a list of lasers, got {lasers!r}")
    if len(lasers) != count:
        raise read.problem("lasers", f"lists {len(lasers)} lasers, but num_lasers is {count}")

    by_id: dict[int, dict[str, float]] = {}
    for index, laser in enumerate(lasers):
        key = f"lasers[{index}]"
        values = {name: read.get(laser, name, f"{key}.{name}") for name in REQUIRED}
        laser_id = read.integer(values.pop("laser_id"), f"{key}.laser_id")
        if not 0 <= laser_id < count:
            raise read.problem(f"{key}.laser_id", f"must be 0..{count - 1}, got {laser_id}")
        if laser_id in by_id:
            raise read.problem(f"{key}.laser_id", f"laser {laser_id} appears twice")
        numbers = {name: read.number(value, f"{key}.{name}") for name, value in values.items()}
        assert isinstance(laser, Mapping)
        numbers["horiz_offset_correction"] = read.number(
            laser.get("horiz_offset_correction", 0.0), f"{key}.horiz_offset_correction"
        )
        if abs(numbers["vert_correction"]) > math.pi / 2:
            raise read.problem(
                f"{key}.vert_correction", f"must be within -pi/2..pi/2 rad, got {numbers['vert_correction']!r}"
            )
        if abs(numbers["rot_correction"]) > math.pi:
            raise read.problem(
                f"{key}.rot_correction", f"must be within -pi..pi rad, got {numbers['rot_correction']!r}"
            )
        by_id[laser_id] = numbers

    ordered = [by_id[laser_id] for laser_id in range(count)]
    model = velodyne_model(count, [math.degrees(laser["vert_correction"]) for laser in ordered], read)
    channels = []
    for laser_id, laser in enumerate(ordered):
        vertical, turn = laser["vert_correction"], laser["rot_correction"]
        channel: dict[str, object] = {
            "elevation_deg": math.degrees(vertical),
            "azimuth_offset_deg": math.degrees(turn),
        }
        offset = model.firing_offset_us(laser_id)
        if offset is not None:
            channel["firing_offset_us"] = offset
        up, side = laser["vert_offset_correction"], laser["horiz_offset_correction"]
        if up or side:
            # the driver's origin at head azimuth 0 (module docstring): Rz(rot_correction) applied
            # to (-o_v sin v, o_h, o_v cos v)
            x, y = -up * math.sin(vertical), side
            channel["origin_m"] = [
                x * math.cos(turn) - y * math.sin(turn),
                x * math.sin(turn) + y * math.cos(turn),
                up * math.cos(vertical),
            ]
        channels.append(channel)

    keys: dict[str, object] = {
        "name": f"velodyne_{model.name.lower().replace('-', '')}_calibrated",
        "source": f"Velodyne {model.name} calibration (ROS driver db.yaml, {count} lasers); "
        f"timing from the user manual; ranges, noise and physics from the {model.preset} preset",
        "range_resolution_m": resolution,
        "channels": channels,
    }
    if model.cycle_us is not None:
        keys["rotation_hz"] = ROTATION_HZ
        keys["columns_per_rotation"] = int(round(1e6 / (ROTATION_HZ * model.cycle_us)))
    if model.range_max_m is not None:
        keys["range_max_m"] = model.range_max_m
    return Calibration(vendor="velodyne", preset=model.preset, keys=keys)
