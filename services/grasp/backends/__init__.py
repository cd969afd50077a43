"""Grasp backends, one file each, registered by name in :mod:`anypart.grasp.registry`."""
