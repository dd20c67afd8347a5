"""Geometry: meshes in, ray hits out. Only :mod:`sensorsim.geometry.scene` touches the native core."""
