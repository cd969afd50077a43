"""Grasp backends, one module each (Contact-GraspNet a package: its backend, network and kernels together),
registered by name in :mod:`anypart.grasp.registry`."""
