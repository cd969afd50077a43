"""Grasp replicas with scene affinity (services/orchestrator/replicas.py): a scene's PrepareScene and
PredictGrasps meet on one replica, a replica that goes down hands its keys to the next, and the targets users
write (lists, DNS names, address literals) are read as they mean."""
from __future__ import annotations

import asyncio

import numpy as np
import pytest

from anypart.orchestrator.replicas import ReplicaSet, rendezvous_order, resolve, static_addresses
from anypart.options import GraspOptions
from anypart.orchestrator.stages import Endpoints, GrpcStages
from tests.helpers import ServerThread, config


def test_targets_are_read_as_written():
    assert static_addresses("ipv4:127.0.0.1:1,127.0.0.1:2") == ["127.0.0.1:1", "127.0.0.1:2"]
    assert static_addresses("10.0.0.1:5,10.0.0.2:5") == ["10.0.0.1:5", "10.0.0.2:5"]
    assert static_addresses("127.0.0.1:50054") == ["127.0.0.1:50054"]
    assert static_addresses("[::1]:50054") == ["[::1]:50054"]
    assert static_addresses("unix:/tmp/grasp.sock") == ["unix:/tmp/grasp.sock"]
    assert static_addresses("grasp:50054") is None and static_addresses("dns:///anypart-grasp:50054") is None
    assert resolve("dns:///localhost:7") == ["127.0.0.1:7"]  # one server, not a v4 and a v6 "replica"
    assert resolve("no-such-host.invalid:7") == []
    with pytest.raises(ValueError, match="lists no address"):
        ReplicaSet("ipv4:", lambda a: (a, None))


def test_rendezvous_moves_only_the_keys_of_a_replica_that_leaves():
    addrs = [f"10.0.0.{i}:1" for i in range(4)]
    keys = [f"scene-{i}" for i in range(400)]
    before = {k: rendezvous_order(k, addrs)[0] for k in keys}
    after = {k: rendezvous_order(k, addrs[:3])[0] for k in keys}
    moved = [k for k in keys if before[k] != after[k]]
    assert moved and all(before[k] == addrs[3] for k in moved)
    share = np.bincount([addrs.index(v) for v in before.values()], minlength=4) / len(keys)
    assert share.min() > 0.15  # spread over every replica


def test_a_scene_is_predicted_where_it_was_prepared_and_survives_a_replica_going_down(mug_scene):
    from anypart.grasp.server import create as gr

    reps = [ServerThread(*gr("antipodal", config())) for _ in range(2)]
    s = mug_scene
    mask = s.mask("handle")
    stages = GrpcStages(Endpoints("127.0.0.1:1", "127.0.0.1:1", ",".join(r.address for r in reps)))

    async def go():
        hits = 0
        for i in range(12):  # with round-robin about half of these would miss their scene
            key = f"scene-{i}"
            await stages.prepare_scene(key, s.depth, s.K, 30)
            hits += (await stages.predict(key, mask, GraspOptions(top_k=3), 30)) is not None
        reps[0].stop()  # one replica gone: every key still gets grasps (prepared on the survivor)
        for i in range(6):
            key = f"after-{i}"
            await stages.prepare_scene(key, s.depth, s.K, 30)
            g = await stages.predict(key, mask, GraspOptions(top_k=3), 30)
            assert g is not None and len(g) > 0
        await stages.close()
        return hits

    try:
        assert asyncio.run(go()) == 12
    finally:
        for r in reps:
            r.stop()


def test_a_dns_target_is_re_resolved_and_a_replica_that_left_is_closed(monkeypatch):
    from anypart.orchestrator import replicas

    answers = [[], ["10.0.0.1:5", "10.0.0.2:5"], ["10.0.0.2:5", "10.0.0.3:5"], []]
    monkeypatch.setattr(replicas, "resolve", lambda target: answers.pop(0))
    closed = []

    class Channel:
        def __init__(self, addr):
            self.addr = addr

        async def close(self, grace=None):
            closed.append((self.addr, grace))

    rs = replicas.ReplicaSet("dns:///grasp:5", lambda a: (f"stub-{a}", Channel(a)), resolve_every_s=0.0)

    async def go():
        out = [sorted(a for a, _ in await rs.order("k")) for _ in range(4)]
        await asyncio.sleep(0)  # the retiring closes run as tasks
        return out

    unresolved, first, second, hiccup = asyncio.run(go())
    assert unresolved == ["dns:///grasp:5"]  # nothing resolved yet: one channel on the name, gRPC resolves it
    assert first == ["10.0.0.1:5", "10.0.0.2:5"] and second == ["10.0.0.2:5", "10.0.0.3:5"]
    assert hiccup == second  # a failed resolution keeps the replicas known so far
    # the ones that left are closed, after the calls in flight on them (a grace, not a cancel)
    grace = replicas.ReplicaSet.RETIRE_GRACE_S
    assert closed == [("dns:///grasp:5", grace), ("10.0.0.1:5", grace)]


def test_a_call_in_flight_on_a_replica_that_leaves_the_set_finishes(mug_scene, monkeypatch):
    """A real grasp server leaves the resolved set while a PredictGrasps with inline depth runs on it: the call
    completes (its channel closes with a grace), and the next call goes to the replica that stayed."""
    from anypart.grasp.server import create as gr
    from anypart.orchestrator import replicas

    reps = [ServerThread(*gr("antipodal", config())) for _ in range(2)]
    answers = [[r.address for r in reps]]
    monkeypatch.setattr(replicas, "resolve", lambda target: answers[-1])
    stages = GrpcStages(Endpoints("127.0.0.1:1", "127.0.0.1:1", "dns:///grasp.test:5"))
    s, mask = mug_scene, mug_scene.mask("handle")

    async def go():
        stages._open()
        stages._grasps.resolve_every_s = 0.0
        key = next(f"k{i}" for i in range(100) if replicas.rendezvous_order(f"k{i}", answers[0])[0] == reps[0].address)
        call = asyncio.create_task(stages.predict(key, mask, GraspOptions(top_k=3), 30, depth=s.depth, K=s.K))
        await asyncio.sleep(0.05)  # the call is on replica 0 now
        answers.append([reps[1].address])  # replica 0 leaves the set
        order = await stages._grasp_order("other")
        grasps = await call
        await stages.close()
        return grasps, [a for a, _ in order]

    try:
        grasps, order = asyncio.run(go())
    finally:
        for r in reps:
            r.stop()
    assert len(grasps) == 3 and order == [reps[1].address]


def test_an_empty_grasp_list_is_refused_at_start():
    from anypart.orchestrator.server import endpoints_from_env

    with pytest.raises(ValueError, match="ANYPART_GRASP_ADDR"):
        endpoints_from_env(grasp="ipv4:")
    assert endpoints_from_env(grasp="127.0.0.1:1,127.0.0.1:2").grasp == "127.0.0.1:1,127.0.0.1:2"
