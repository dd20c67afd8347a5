"""Driver-exact point layouts: a scan's records as a ROS driver publishes them (``layout=NAME``).

A sensorsim cloud (:mod:`sensorsim.io.cloud`) has one layout of its own, packed, with our units.
A driver layout is the record of a real driver's ``sensor_msgs/PointCloud2``, field for field:
the same names, types, byte offsets and ``point_step`` (padding included), and the driver's
units. ``records(cloud, rows=...)`` converts; it is what the frames stream, the PointCloud2
messages and, with the padding dropped (``packed``), the PCD, PLY and NPY files hold.

=================  ====  =====================================================================
layout             step  fields (offset: type), as in the driver's source
=================  ====  =====================================================================
velodyne           22    x 0, y 4, z 8, intensity 12: f32, ring 16: u16, time 18: f32
                         (velodyne_pointcloud PointcloudXYZIRT: setPointCloud2Fields packs them)
ouster_original    48    x 0, y 4, z 8: f32 (+4 pad, PCL_ADD_POINT4D), intensity 16: f32,
                         t 20: u32, reflectivity 24: u16, ring 26: u16, ambient 28: u16,
                         range 32: u32 (ouster-ros os_point.h ouster_ros::Point, EIGEN_ALIGN16)
ouster_native      48    x 0, y 4, z 8: f32 (+4 pad), t 16: u32, ring 20: u16, range 24: u32,
                         signal 28: u16, reflectivity 30: u8, flags 31: u8, near_ir 32: u16,
                         window 34: u8 (ouster-ros sensor_point_types.h,
                         Point_RNG19_RFL8_SIG16_NIR16: the default single-return profile)
livox              20    offset_time 0: u32, x 4, y 8, z 12: f32, reflectivity 16, tag 17,
                         line 18: u8 (+1 pad) (livox_ros_driver CustomPoint.msg, laid out as
                         its C++ struct and as CDR lays out the elements of CustomMsg.points)
=================  ====  =====================================================================

Units and values (what our model measures, in the driver's terms):

- x, y, z: float32 metres, as every driver publishes them (a world-frame cloud is rounded to
  float32 too: a driver layout is for ROS consumers, whose clouds are float32).
- times: velodyne ``time`` float32 seconds since the scan start; ouster ``t`` and livox
  ``offset_time`` uint32 nanoseconds since the scan start (the message stamp, livox's timebase).
- rings: velodyne ``ring`` 0 = lowest beam (as sensorsim); ouster ``ring`` 0 = highest beam
  (Ouster numbers channels top-down), so it is ``rows - 1 - ring``; livox ``line`` = ring.
- intensity: our dimensionless 0..1 intensity, scaled to the driver's range: velodyne
  ``intensity`` and every ``reflectivity`` are ``round(255 * intensity)`` (8-bit calibrated
  reflectivity scale); Ouster's photon counts (original ``intensity``, native ``signal``) are
  ``round(65535 * intensity)`` (no photon model: the full 16-bit range stands for 0..1).
- ouster ``range`` uint32 millimetres along the beam (0 where there is no return, as the
  driver has it); ``ambient``/``near_ir``, ``flags``, ``window`` and livox ``tag`` are 0 (no
  ambient light, no flags simulated). Padding bytes are 0.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from sensorsim.errors import InvalidInputError

#: the name of sensorsim's own layout (no conversion)
DEFAULT_LAYOUT = "sensorsim"

_F4, _U1, _U2, _U4 = np.dtype("<f4"), np.dtype("u1"), np.dtype("<u2"), np.dtype("<u4")
_MAX_U32 = float(np.iinfo(np.uint32).max)


def _struct(fields: list[tuple[str, np.dtype, int]], itemsize: int) -> np.dtype:
    """A record dtype with explicit offsets and size (the C struct's, padding included)."""
    return np.dtype(
        {
            "names": [f[0] for f in fields],
            "formats": [f[1] for f in fields],
            "offsets": [f[2] for f in fields],
            "itemsize": itemsize,
        }
    )


@dataclass(frozen=True)
class PointLayout:
    """One driver's point record. dtype : exact (offsets and ``itemsize`` = the driver's
    ``point_step``). needs : the sensorsim optional fields the conversion reads. source : where
    the layout is defined."""

    name: str
    dtype: np.dtype
    needs: tuple[str, ...]
    source: str
    fill: Callable[[np.ndarray, np.ndarray, int], None]

    @property
    def packed(self) -> np.dtype:
        """The same fields without padding (what PCD, PLY and NPY files hold)."""
        return np.dtype([(name, self.dtype.fields[name][0]) for name in self.dtype.names or ()])  # type: ignore[index]

    def records(self, cloud: np.ndarray, *, rows: int) -> np.ndarray:
        """``cloud`` (sensorsim records with the fields in ``needs``) in this layout.

        rows : the sensor's number of rings (for the Ouster ring order)."""
        names = set(cloud.dtype.names or ())
        for needed in ("x", "y", "z", "intensity", "ring", "time", *self.needs):
            if needed not in names:
                raise InvalidInputError(f"cloud.{needed}", f"layout {self.name!r} needs the field {needed!r}")
        out = np.zeros(cloud.shape[0], dtype=self.dtype)  # zeros: the padding bytes are 0
        if cloud.shape[0]:
            self.fill(cloud, out, rows)
        return out


def _scaled(values: np.ndarray, scale: float, dtype: np.dtype) -> np.ndarray:
    """``round(scale * values)`` clipped to ``[0, scale]``, NaN as 0, in ``dtype``."""
    scaled = np.rint(np.clip(np.nan_to_num(values.astype(np.float64), nan=0.0), 0.0, 1.0) * scale)
    return scaled.astype(dtype)


def _nanoseconds(seconds: np.ndarray, field: str) -> np.ndarray:
    ns = np.rint(seconds.astype(np.float64) * 1e9)
    bad = ~np.isfinite(ns) | (ns < 0.0) | (ns > _MAX_U32)
    if np.any(bad):
        value = float(seconds[np.argmax(bad)])
        raise InvalidInputError(field, f"a point's time {value!r} s does not fit uint32 nanoseconds (0 .. 4.29 s)")
    return ns.astype(np.uint32)


def _millimetres(metres: np.ndarray) -> np.ndarray:
    mm = np.rint(np.nan_to_num(metres.astype(np.float64), nan=0.0, posinf=0.0, neginf=0.0) * 1e3)
    return np.clip(mm, 0.0, _MAX_U32).astype(np.uint32)


def _top_down(ring: np.ndarray, rows: int) -> np.ndarray:
    if rows < 1 or (ring.size and int(ring.max()) >= rows):
        raise InvalidInputError("layout", f"ring numbers must be below the sensor's {rows} rows")
    return (rows - 1 - ring.astype(np.int64)).astype(np.uint16)


def _xyz(cloud: np.ndarray, out: np.ndarray) -> None:
    for axis in ("x", "y", "z"):
        out[axis] = cloud[axis].astype(np.float32)


def _velodyne(cloud: np.ndarray, out: np.ndarray, rows: int) -> None:
    _xyz(cloud, out)
    out["intensity"] = _scaled(cloud["intensity"], 255.0, _F4)
    out["ring"] = cloud["ring"]
    out["time"] = cloud["time"].astype(np.float32)


def _ouster_original(cloud: np.ndarray, out: np.ndarray, rows: int) -> None:
    _xyz(cloud, out)
    out["intensity"] = _scaled(cloud["intensity"], 65535.0, _F4)
    out["t"] = _nanoseconds(cloud["time"], "cloud.time")
    out["reflectivity"] = _scaled(cloud["intensity"], 255.0, _U2)
    out["ring"] = _top_down(cloud["ring"], rows)
    out["range"] = _millimetres(cloud["range"])


def _ouster_native(cloud: np.ndarray, out: np.ndarray, rows: int) -> None:
    _xyz(cloud, out)
    out["t"] = _nanoseconds(cloud["time"], "cloud.time")
    out["ring"] = _top_down(cloud["ring"], rows)
    out["range"] = _millimetres(cloud["range"])
    out["signal"] = _scaled(cloud["intensity"], 65535.0, _U2)
    out["reflectivity"] = _scaled(cloud["intensity"], 255.0, _U1)


def _livox(cloud: np.ndarray, out: np.ndarray, rows: int) -> None:
    if cloud["ring"].size and int(cloud["ring"].max()) > 255:
        raise InvalidInputError("layout", "livox's line is uint8: the sensor has more than 256 rings")
    out["offset_time"] = _nanoseconds(cloud["time"], "cloud.time")
    _xyz(cloud, out)
    out["reflectivity"] = _scaled(cloud["intensity"], 255.0, _U1)
    out["line"] = cloud["ring"].astype(np.uint8)


LAYOUTS: dict[str, PointLayout] = {
    layout.name: layout
    for layout in (
        PointLayout(
            "velodyne",
            _struct(
                [
                    ("x", _F4, 0),
                    ("y", _F4, 4),
                    ("z", _F4, 8),
                    ("intensity", _F4, 12),
                    ("ring", _U2, 16),
                    ("time", _F4, 18),
                ],
                22,
            ),  # fmt: skip
            (),
            "velodyne_pointcloud PointcloudXYZIRT (PointXYZIRT)",
            _velodyne,
        ),
        PointLayout(
            "ouster_original",
            _struct(
                [
                    ("x", _F4, 0),
                    ("y", _F4, 4),
                    ("z", _F4, 8),
                    ("intensity", _F4, 16),
                    ("t", _U4, 20),
                    ("reflectivity", _U2, 24),
                    ("ring", _U2, 26),
                    ("ambient", _U2, 28),
                    ("range", _U4, 32),
                ],
                48,
            ),  # fmt: skip
            ("range",),
            "ouster-ros point_type original (ouster_ros::Point)",
            _ouster_original,
        ),
        PointLayout(
            "ouster_native",
            _struct(
                [
                    ("x", _F4, 0),
                    ("y", _F4, 4),
                    ("z", _F4, 8),
                    ("t", _U4, 16),
                    ("ring", _U2, 20),
                    ("range", _U4, 24),
                    ("signal", _U2, 28),
                    ("reflectivity", _U1, 30),
                    ("flags", _U1, 31),
                    ("near_ir", _U2, 32),
                    ("window", _U1, 34),
                ],
                48,
            ),  # fmt: skip
            ("range",),
            "ouster-ros point_type native, profile RNG19_RFL8_SIG16_NIR16",
            _ouster_native,
        ),
        PointLayout(
            "livox",
            _struct(
                [
                    ("offset_time", _U4, 0),
                    ("x", _F4, 4),
                    ("y", _F4, 8),
                    ("z", _F4, 12),
                    ("reflectivity", _U1, 16),
                    ("tag", _U1, 17),
                    ("line", _U1, 18),
                ],
                20,
            ),  # fmt: skip
            (),
            "livox_ros_driver CustomMsg's CustomPoint",
            _livox,
        ),
    )
}

#: every name ``layout`` may have
LAYOUT_NAMES: tuple[str, ...] = (DEFAULT_LAYOUT, *LAYOUTS)


def point_layout(name: object, key: str = "layout") -> PointLayout | None:
    """The driver layout called ``name``; None for sensorsim's own (``"sensorsim"`` or None)."""
    if name is None or name == DEFAULT_LAYOUT:
        return None
    if not isinstance(name, str) or name not in LAYOUTS:
        raise InvalidInputError(key, f"unknown layout {name!r}; known: {', '.join(LAYOUT_NAMES)}")
    return LAYOUTS[name]


def fields_for(layout: PointLayout | None, fields: Iterable[str], key: str = "fields") -> tuple[str, ...]:
    """The optional fields a scan must measure for ``layout``: the ones asked for (sensorsim's
    layout) or the layout's own needs (a driver layout has fixed fields: asking for others is an
    error naming ``key``)."""
    asked = tuple(fields)
    if layout is None:
        return asked
    extra = [name for name in asked if name not in layout.needs]
    if extra:
        raise InvalidInputError(
            key, f"layout {layout.name!r} has the driver's fields only; leave out {', '.join(map(repr, extra))}"
        )
    return layout.needs


def packed_driver_dtype(dtype: np.dtype) -> np.dtype | None:
    """The packed form of a driver layout's dtype when ``dtype`` is one (padded or packed), else None."""
    for layout in LAYOUTS.values():
        if dtype == layout.dtype or dtype == layout.packed:
            return layout.packed
    return None
