"""Orchestration behind the HTTP API, free of any web framework: the scene store, the cache of
built scenes, scan and depth requests turned into blocks of bytes.

Everything here raises the domain exceptions of :mod:`sensorsim.errors`; the API maps them to
status codes in one place.
"""
