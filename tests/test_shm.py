"""Depth through shared memory between co-located servers (anypart.serving.shm): the files, every refusal, and
the orchestrator's stages against real grasp servers with and without a shared directory."""
from __future__ import annotations

import asyncio
import logging
import os
import re

import numpy as np
import pytest

from anypart.errors import FailedPrecondition, InvalidArgument, NotFound
from anypart.serving.shm import SHM_DIR_ENV, SharedFrames, check_directory, read_frame
from tests.helpers import ServerThread, config


@pytest.fixture
def shm_dir(tmp_path):
    d = tmp_path / "shm"
    d.mkdir(mode=0o700)
    return str(d)


def test_a_frame_is_written_once_read_exactly_and_removed(shm_dir):
    frames = SharedFrames(shm_dir)
    depth = np.random.default_rng(0).uniform(0.2, 2.0, (48, 64)).astype(np.float32)
    key = frames.put(depth)
    assert re.fullmatch(r"[0-9a-f]{32}", key), key  # 128 random bits, the only names a server opens
    path = os.path.join(shm_dir, key)
    assert os.stat(path).st_mode & 0o777 == 0o600
    assert bytes(read_frame(shm_dir, key, depth.nbytes, "k")) == depth.tobytes()
    assert frames.put(depth) != key  # a fresh random name per frame
    frames.drop(key)
    frames.drop(key)  # twice: no error
    assert not os.path.exists(path)


def test_every_bad_frame_or_directory_is_refused(shm_dir, tmp_path):
    open_dir = tmp_path / "open"
    open_dir.mkdir(mode=0o755)
    os.chmod(open_dir, 0o755)
    with pytest.raises(ValueError, match="mode 0700"):
        check_directory(str(open_dir))
    with pytest.raises(ValueError, match="not a directory"):
        check_directory(__file__)
    with pytest.raises(ValueError):
        SharedFrames(str(tmp_path / "missing"))
    with pytest.raises(FailedPrecondition) as e:
        read_frame(None, "0" * 32, 16, "depth_shm_key")
    assert e.value.reason == "SHM_DISABLED"
    for bad in ("../../etc/passwd", "A" * 32, "0" * 31, ""):
        with pytest.raises(InvalidArgument):
            read_frame(shm_dir, bad, 16, "depth_shm_key")
    with pytest.raises(NotFound) as e:
        read_frame(shm_dir, "0" * 32, 16, "depth_shm_key")
    assert e.value.reason == "SHM_NOT_FOUND"
    key = SharedFrames(shm_dir).put(np.zeros(4, np.float32))
    with pytest.raises(InvalidArgument, match="needs 64"):  # 16 bytes where the depth's size needs 64
        read_frame(shm_dir, key, 64, "depth_shm_key")
    target = tmp_path / "elsewhere"
    target.write_bytes(b"\0" * 16)
    os.symlink(target, os.path.join(shm_dir, "1" * 32))
    with pytest.raises(InvalidArgument, match="cannot be opened"):  # never follows a link out of the directory
        read_frame(shm_dir, "1" * 32, 16, "depth_shm_key")


def _grasp_server(monkeypatch, directory: str | None):
    from anypart.grasp.server import create as gr

    if directory:
        monkeypatch.setenv(SHM_DIR_ENV, directory)
    else:
        monkeypatch.delenv(SHM_DIR_ENV, raising=False)
    return ServerThread(*gr("antipodal", config()))


def test_stages_send_depth_through_shared_memory_with_the_same_grasps(monkeypatch, shm_dir, mug_scene):
    from anypart.options import GraspOptions
    from anypart.orchestrator.stages import Endpoints, GrpcStages

    server = _grasp_server(monkeypatch, shm_dir)
    s, mask = mug_scene, mug_scene.mask("handle")
    via_shm = GrpcStages(Endpoints("127.0.0.1:1", "127.0.0.1:1", server.address), shm_dir=shm_dir)
    inline = GrpcStages(Endpoints("127.0.0.1:1", "127.0.0.1:1", server.address))
    puts = []
    put = via_shm._shm.put
    via_shm._shm.put = lambda a: puts.append(put(a)) or puts[-1]

    async def go():
        a = await via_shm.predict("k1", mask, GraspOptions(top_k=3, seed=1), 30, depth=s.depth, K=s.K)
        b = await inline.predict("k2", mask, GraspOptions(top_k=3, seed=1), 30, depth=s.depth, K=s.K)
        await via_shm.prepare_scene("k3", s.depth, s.K, 30)  # PrepareScene too, then a prediction on it
        c = await via_shm.predict("k3", mask, GraspOptions(top_k=3, seed=1), 30)
        await via_shm.close()
        await inline.close()
        return a, b, c

    try:
        a, b, c = asyncio.run(go())
    finally:
        server.stop()
    assert len(puts) == 2 and all(puts)  # both depth-carrying calls went through shared memory
    assert len(a) == 3 and np.allclose(a.poses, b.poses) and np.allclose(c.poses, b.poses)
    assert os.listdir(shm_dir) == []  # every frame removed after its call


def test_a_grasp_server_without_the_directory_gets_depth_inline(monkeypatch, shm_dir, mug_scene, caplog):
    from anypart.options import GraspOptions
    from anypart.orchestrator.stages import Endpoints, GrpcStages

    server = _grasp_server(monkeypatch, None)  # another host, in effect
    stages = GrpcStages(Endpoints("127.0.0.1:1", "127.0.0.1:1", server.address), shm_dir=shm_dir)
    s, mask = mug_scene, mug_scene.mask("handle")

    async def go():
        first = await stages.predict("k1", mask, GraspOptions(top_k=3), 30, depth=s.depth, K=s.K)
        off = stages._shm
        second = await stages.predict("k2", mask, GraspOptions(top_k=3), 30, depth=s.depth, K=s.K)
        await stages.close()
        return first, off, second

    try:
        with caplog.at_level(logging.WARNING, logger="anypart.orchestrator.stages"):
            first, off, second = asyncio.run(go())
    finally:
        server.stop()
    assert len(first) == 3 and len(second) == 3
    assert off is None and "SHM_DISABLED" in caplog.text  # said once, then inline for good
    assert os.listdir(shm_dir) == []


@pytest.mark.parametrize("use_shm", [True, False])
def test_large_frames_are_copied_off_the_event_loop(shm_dir, monkeypatch, use_shm):
    """A frame above LOOP_COPY_MAX_BYTES is written to shared memory / encoded into the request in a worker
    thread (the loop serves every other caller meanwhile); a 640x480 one stays on the loop (a thread hop costs
    more than its copy)."""
    import threading

    from anypart.geometry import Intrinsics
    from anypart.orchestrator import stages as st
    from anypart.v1 import common_pb2

    threads: list[tuple[str, str]] = []

    def recording(name, fn):
        def wrapper(*args, **kwargs):
            threads.append((name, threading.current_thread().name))
            return fn(*args, **kwargs)
        return wrapper

    monkeypatch.setattr(st, "serialize_with", recording("serialize_with", st.serialize_with))
    stages = st.GrpcStages(st.Endpoints("127.0.0.1:1", "127.0.0.1:1", "127.0.0.1:1"),
                           shm_dir=shm_dir if use_shm else None)
    if use_shm:
        monkeypatch.setattr(stages._shm, "put", recording("shm.put", stages._shm.put))
    sent = []

    async def fake_grasp_call(method, request, timeout, scene_key, first=None):
        sent.append(request)
        return "127.0.0.1:1", None

    async def fake_call(stage, method, request, timeout, request_id):
        sent.append(request)
        return type("R", (), {"boxes": []})()

    monkeypatch.setattr(stages, "_grasp_call", fake_grasp_call)
    monkeypatch.setattr(stages, "_call", fake_call)
    K = Intrinsics(500.0, 500.0, 320.0, 240.0)

    async def main():
        loop_thread = threading.current_thread().name
        for h, w in ((480, 640), (1536, 2048)):  # 1.2 MB and 12.6 MB of float32
            threads.clear()
            depth = np.full((h, w), 0.8, np.float32)
            rgb = np.zeros((h, w, 3), np.uint8)
            await stages.prepare_scene("k", depth, K, 5.0)
            await stages.detect("r", rgb, ["mug"], 5.0, depth=depth)
            big = depth.nbytes > st.LOOP_COPY_MAX_BYTES
            assert threads and all((t != loop_thread) is big for _, t in threads), (h, w, threads)
            assert {n for n, _ in threads} == ({"shm.put", "serialize_with"} if use_shm else {"serialize_with"})
        return loop_thread

    asyncio.run(main())
    prepare = sent[-2]
    if isinstance(prepare, bytes):  # serialized by hand (anypart.wire.serialize_with)
        prepare = st.grasp_pb2.PrepareSceneRequest.FromString(prepare)
    if use_shm:
        assert prepare.depth_shm_key and not prepare.depth.data
    else:
        assert prepare.depth.encoding == common_pb2.DEPTH_ENCODING_FLOAT32 and len(prepare.depth.data) == 1536 * 2048 * 4
    assert not os.listdir(shm_dir)  # every frame removed when its call returned
