"""A service a remote robot cannot crash, stall or mislead (issue 12): bounded inputs, canonical errors, faults."""
from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

from tests.crash_scene import plane_and_box  # noqa: F401  (the frame that crashed the grasp server)


@pytest.mark.slow
def test_exact_plane_and_box_frame_does_not_crash_contact_graspnet():
    """The frame that killed the grasp server with SIGSEGV inside scipy's cKDTree (flush-to-zero mode set by the
    model's torch set-up). Run in a child process: a crash must not take the test runner with it."""
    code = textwrap.dedent("""
        import faulthandler; faulthandler.enable()
        from tests.crash_scene import plane_and_box
        from anypart.grasp.registry import GRASP_BACKENDS
        from anypart.grasp.scene import prepare_scene
        from anypart.grasp.stage import predict_grasps
        depth, K, top = plane_and_box()
        backend = GRASP_BACKENDS.create("contact-graspnet"); backend.load()
        grasps = predict_grasps(backend, prepare_scene(depth, K), top)
        print("grasps", len(grasps))
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "grasps" in r.stdout
