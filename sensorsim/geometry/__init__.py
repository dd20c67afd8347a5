"""Geometry: meshes in, ray hits out, and the native kernels the sensor layer needs around a cast.

Only this package touches the native core, through ``sensorsim.geometry.scene.native``:
:mod:`~sensorsim.geometry.scene` (the Scene and its casts), :mod:`~sensorsim.geometry.measure_kernel`
(the measurement model's kernel) and :mod:`~sensorsim.geometry.ray_rows` (bulk row copies of rays).
:class:`~sensorsim.geometry.engine.RayEngine` is the interface a caller casts rays through.
"""
