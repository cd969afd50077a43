"""The region grouping head (anypart.lite.groupnet) and its trainer (anypart.train.groups)."""
from __future__ import annotations

import json
import os

import numpy as np
import pytest

from anypart.lite import groupnet, partnet


def test_accept_rules_grow_from_the_best_region_by_affinity():
    p = np.array([[0.9, 0.5, 0.1, 0.05]], np.float32)
    aff = np.array([[[1.0, 0.2, 0.8, 0.6],
                     [0.2, 1.0, 0.1, 0.1],
                     [0.8, 0.1, 1.0, 0.3],
                     [0.6, 0.1, 0.3, 1.0]]], np.float32)
    own = p >= min(partnet.ACCEPT_PROB, partnet.ACCEPT_REL * p.max())
    assert (groupnet.accept_regions(p, None, "rule") == own).all()  # the part head's own rule, unchanged
    assert groupnet.accept_regions(p, aff, "grow", 0.5).tolist() == [[True, False, True, True]]
    assert groupnet.accept_regions(p, aff, "grow", 0.7).tolist() == [[True, False, True, False]]
    assert groupnet.accept_regions(p, aff, "rule_or_grow", 0.7).tolist() == [[True, True, True, False]]
    assert groupnet.accept_regions(p, aff, "rule_and_grow", 0.7).tolist() == [[True, False, False, False]]
    # mix: 0.5 * p / p_best + 0.5 * affinity to the best >= 0.6
    assert groupnet.accept_regions(p, aff, "mix", 0.6, 0.5).tolist() == [[True, False, False, False]]
    assert groupnet.accept_regions(p, aff, "mix", 0.45, 0.5).tolist() == [[True, False, True, False]]
    # padding is never accepted, the best region always is (the gate has passed before)
    valid = np.array([[True, True, True, False]])
    assert groupnet.accept_regions(p, aff, "grow", 0.5, valid=valid).tolist() == [[True, False, True, False]]
    assert groupnet.accept_regions(p, np.zeros_like(aff), "grow", 0.5).tolist() == [[True, False, False, False]]
    with pytest.raises(ValueError, match="rule must be one of"):
        groupnet.accept_regions(p, aff, "largest")
    with pytest.raises(ValueError, match="needs the pair affinities"):
        groupnet.accept_regions(p, None, "grow")


def test_region_parts_label_regions_by_the_part_holding_most_of_them():
    from anypart.train.groups import OFF, UNSURE, pair_targets, region_parts

    t_handle = np.array([0.9, 0.6, 0.1, 0.0, 0.0, 0.3], np.float32)
    t_body = np.array([0.1, 0.4, 0.9, 0.1, 0.0, 0.3], np.float32)
    samples = {"counts": np.array([[10, 10, 10, 10, 0, 10]], np.float32), "crop": np.array([0, 0, 0, 0]),
               "kinds": ["present", "present", "absent part", "present"],
               "targets": np.stack([t_handle, t_body, np.zeros(6, np.float32), t_handle])}  # a synonym's copy
    lab = region_parts(samples, 1)
    # 0-2 on parts; 3 mostly off the object (a neighbour); 4 padding; 5 covered by the parts, none holding most
    assert lab[0, 0] == lab[0, 1] != lab[0, 2] >= 0 and lab[0, 3] == OFF and lab[0, 4] == lab[0, 5] == UNSURE
    same, w = pair_targets(lab, samples["counts"] > 0)
    assert same[0, 0, 1] and not same[0, 0, 2] and not same[0, 3, 3] and w[0, 0, 3] and not w[0, 0, 5]
    two_off = np.array([[OFF, OFF, 0]])
    assert not pair_targets(two_off, np.ones((1, 3), bool))[1][0, 0, 1]  # two neighbours' regions: unknown


def _tiny_group_dir(tmp_path, rule="grow", threshold=0.5, seed=0):
    import torch

    from anypart.train.parts import save_head

    torch.manual_seed(seed)
    net = groupnet.GroupNet(groupnet.GroupNetConfig(n_features=30, hidden=8))
    save_head(net, {"config": net.config.to_dict(), "rule": {"name": rule, "threshold": threshold}},
              str(tmp_path), groupnet.GROUP_WEIGHTS_FILE, groupnet.GROUP_CARD_FILE)
    return net


def test_a_grouping_head_loads_strictly_and_its_rule_and_hash_are_served(tmp_path):
    import shutil

    from safetensors.torch import load_file, save_file

    from anypart.errors import FailedPrecondition
    from anypart.lite import model as lite

    for f in (partnet.WEIGHTS_FILE, partnet.CARD_FILE):
        shutil.copy(os.path.join(lite.WEIGHTS_DIR, f), tmp_path / f)
    _tiny_group_dir(tmp_path)
    m = partnet.PartModel(str(tmp_path))
    assert m.group is not None and m.group.rule == "grow" and m.group.net.config.hidden == 8
    assert m.sha256 == f"{partnet.weights_sha256(str(tmp_path))}+" \
                       f"{partnet.weights_sha256(str(tmp_path), groupnet.GROUP_WEIGHTS_FILE)}"
    assert partnet.part_weights_sha256(str(tmp_path)) == m.sha256
    a = m.group.affinity(np.random.default_rng(0).normal(size=(5, 40)).astype(np.float32))
    assert a.shape == (5, 5) and np.allclose(a, a.T, atol=1e-6) and ((a >= 0) & (a <= 1)).all()
    state = load_file(str(tmp_path / groupnet.GROUP_WEIGHTS_FILE))
    dropped = sorted(state)[0]
    del state[dropped]
    save_file(state, str(tmp_path / groupnet.GROUP_WEIGHTS_FILE))
    with pytest.raises(FailedPrecondition, match=f"missing \\['{dropped}'\\]"):
        partnet.PartModel(str(tmp_path))
    _tiny_group_dir(tmp_path, rule="largest")
    with pytest.raises(FailedPrecondition, match="names rule 'largest'"):
        partnet.PartModel(str(tmp_path))


def test_the_segmenter_grows_the_part_with_the_grouping_head_unless_told_not_to(tmp_path):
    import shutil

    from anypart.errors import InvalidArgument
    from anypart.lite import model as lite
    from anypart.segmenter.backends.lite_regions import LiteRegionsSegmenter

    for f in (partnet.WEIGHTS_FILE, partnet.CARD_FILE):
        shutil.copy(os.path.join(lite.WEIGHTS_DIR, f), tmp_path / f)
    _tiny_group_dir(tmp_path, rule="grow", threshold=0.0)  # every region joins the best one
    from tests.test_lite_regions import _crop

    rgb, depth = _crop()
    grown = partnet.PartModel(str(tmp_path))
    m_on, _, ok = grown.segment(rgb, depth, "mug handle")
    m_off, _, ok_off = grown.segment(rgb, depth, "mug handle", grouping=False)
    from anypart.lite.regions import paste, propose

    reg = propose(rgb, depth, n_features=grown.net.config.n_features)
    whole = paste(reg, np.arange(reg.n) < partnet.MAX_REGIONS, rgb.shape[:2])
    assert ok and ok_off and (m_on == whole).all() and m_off.sum() < m_on.sum()
    seg = LiteRegionsSegmenter("lite-regions", local_dir=str(tmp_path), grouping="off")
    seg.load()
    assert (seg.segment(rgb, "handle", "mug", depth)[0] == m_off).all()
    assert seg.describe()["weights_sha256"] == grown.sha256
    with pytest.raises(InvalidArgument, match="grouping"):
        LiteRegionsSegmenter("lite-regions", local_dir=str(tmp_path), grouping="maybe").load()


@pytest.mark.slow
def test_a_trained_grouping_head_tells_parts_apart_where_a_random_one_cannot(tmp_path):
    """Crops of trained types rendered now: a head trained on half of them against random heads on the other half
    (labelled region pairs on the right side of 0.5); and the fold trainer never renders a held-out type."""
    import torch

    from anypart.robot.objects.split import HELD_OUT_TYPES
    from anypart.train.groups import (RULE_GRID, SEEN_TOLERANCE, affinities, pair_accuracy, region_parts, rule_name,
                                      train, train_group)
    from anypart.train.lite import training_types
    from anypart.train.parts import build_samples, render_crops

    crops = render_crops(24, 77, training_types())
    samples = build_samples(crops, 0)
    labels = region_parts(samples, len(crops))
    F, A = samples["features"], samples["counts"]
    half = np.arange(len(crops)) % 2 == 0
    net, losses = train_group(F, A, labels, np.nonzero(half)[0], steps=60, hidden=32,
                              threads=1)  # measured: pair accuracy 0.62, random heads 0.38
    test = np.nonzero(~half)[0]
    trained = pair_accuracy(affinities(net, F, A, test), labels[test], A[test])
    randoms = []
    for s in range(3):
        torch.manual_seed(100 + s)
        r = groupnet.GroupNet(groupnet.GroupNetConfig(n_features=30, hidden=32)).eval()
        randoms.append(pair_accuracy(affinities(r, F, A, test), labels[test], A[test]))
    assert losses[-1] < losses[0] and trained > max(randoms) + 0.1, (trained, randoms)

    card = train(str(tmp_path), n_scenes=8, steps=3, part_steps=3, seed=0, folds=2, hidden=8, part_hidden=16,
                 threads=1, say=lambda *a: None, rule_scenes=4)
    unseen = [t for f in card["folds"]["folds"] for t in f["unseen_types"]]
    assert unseen and not set(unseen) & set(HELD_OUT_TYPES)
    # the rule: the folds' best among those costing the shipped part head at most SEEN_TOLERANCE on trained types
    table, seen = card["folds"]["unseen_types_part_iou"], card["seen_types_part_iou"]["by_rule"]
    allowed = [k for k in seen if seen[k] >= seen["rule"] - SEEN_TOLERANCE]
    chosen = rule_name(card["rule"]["name"], card["rule"]["threshold"], card["rule"]["mix_weight"])
    assert set(table) == set(seen) == {rule_name(*r) for r in RULE_GRID} and "rule" in allowed
    assert chosen in allowed and table[chosen]["part_iou"] == max(table[k]["part_iou"] for k in allowed)
    loaded = partnet.GroupModel(str(tmp_path))
    assert loaded.rule == card["rule"]["name"] and json.load(open(tmp_path / groupnet.GROUP_CARD_FILE))["command"] \
        .startswith("anypart train groups")
