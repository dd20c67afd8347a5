"""Routers: parse and serialise only; the work is in ``sensorsim.service``."""
