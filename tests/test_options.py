"""One options type (anypart.options): zeros read as the defaults, limits named by field, both protos derived."""
from __future__ import annotations

import pytest

from anypart.errors import InvalidArgument
from anypart.options import DEFAULT_DETECTION_THRESHOLD, DEFAULT_TOP_K, MAX_TOP_K, GraspOptions
from anypart.v1 import anypart_pb2, common_pb2, grasp_pb2


def test_zero_proto_values_are_the_defaults_on_both_messages():
    assert GraspOptions.from_proto(anypart_pb2.GraspPartOptions()) == GraspOptions()
    g = GraspOptions.from_proto(grasp_pb2.GraspOptions())
    assert g.top_k == DEFAULT_TOP_K and g.detection_threshold == DEFAULT_DETECTION_THRESHOLD
    assert g.mask_encoding == common_pb2.MASK_ENCODING_RLE


def test_a_request_round_trips_and_the_grasp_message_carries_its_three_fields():
    o = GraspOptions(top_k=3, mode=common_pb2.CONDITIONING_MODE_POST_FILTER, seed=7, detection_threshold=0.25,
                     box_fallbacks=2, mask_encoding=common_pb2.MASK_ENCODING_PNG, grasp_backend="antipodal")
    assert GraspOptions.from_proto(o.part_proto()) == o
    g = o.grasp_proto()
    assert (g.top_k, g.mode, g.seed) == (3, common_pb2.CONDITIONING_MODE_POST_FILTER, 7)
    assert GraspOptions.from_proto(g) == GraspOptions(top_k=3, mode=common_pb2.CONDITIONING_MODE_POST_FILTER, seed=7)


def test_every_field_outside_its_limits_is_named_at_once():
    bad = GraspOptions(top_k=MAX_TOP_K + 1, mode=9, box_fallbacks=5, detection_threshold=float("inf"),
                       mask_encoding=99, grasp_backend="x" * 101)
    names = [f for f, _ in bad.violations()]
    assert names == ["options.top_k", "options.mode", "options.detection_threshold", "options.box_fallbacks",
                     "options.mask_encoding", "options.grasp_backend"]
    with pytest.raises(InvalidArgument) as e:
        bad.validate()
    assert [f for f, _ in e.value.violations] == names
    assert GraspOptions(top_k=MAX_TOP_K).validate().top_k == MAX_TOP_K
