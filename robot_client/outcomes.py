"""Trial outcomes in the paper's categories, judged from what the simulator saw."""
from __future__ import annotations

from dataclasses import dataclass, field

SUCCESS = "success"
NO_GRASP = "could not produce a grasp"
DEPTH = "grasp depth issue"
SLIPPED = "grippers slipped"
WRONG_PART = "grasped wrong part"
WRONG_OBJECT = "grasped wrong object"
MISALIGNED = "grasp misaligned"
KINEMATICS = "kinematics issue"
CANNOT_HOLD = "cannot hold"  # the robot declined: every grasp it could reach would let the object turn in the grip
CATEGORIES = (SUCCESS, NO_GRASP, DEPTH, SLIPPED, WRONG_PART, WRONG_OBJECT, MISALIGNED, KINEMATICS, CANNOT_HOLD)

LIFT_SUCCESS_M = 0.10  # the paper's rule: the object's lowest point at least this far above the table, still held


@dataclass
class Observation:
    produced: bool  # the cluster returned at least one grasp
    feasible: bool = False  # a grasp passed IK, limits and collision checks
    target_body: int = -1
    target_links: frozenset = frozenset()
    contacts_closed: set = field(default_factory=set)  # (body, link) between both fingers after closing
    contacts_held: set = field(default_factory=set)  # ... after lift and hold
    lift_m: dict = field(default_factory=dict)  # body -> height its frame gained, m
    clearance_m: dict = field(default_factory=dict)  # body -> its lowest point above the table after the hold, m
    tcp_offset_along_m: float = 0.0  # TCP to the target part's nearest point, along the approach
    tcp_offset_lateral_m: float = 1.0  # ... perpendicular to it
    cannot_hold: bool = False  # no feasible grasp, and the robot declined a reachable one for the weight's torque


def classify(o: Observation) -> str:
    if not o.produced:
        return NO_GRASP
    if not o.feasible:
        return CANNOT_HOLD if o.cannot_hold else KINEMATICS
    lifted = {b for b, dz in o.clearance_m.items() if dz >= LIFT_SUCCESS_M}
    held_bodies = {b for b, _ in o.contacts_held}
    if o.target_body in lifted and o.target_body in held_bodies:
        held_links = {l for b, l in o.contacts_held if b == o.target_body}
        return SUCCESS if held_links & set(o.target_links) else WRONG_PART
    if lifted & held_bodies:
        return WRONG_OBJECT
    if o.contacts_closed:
        closed_target = {l for b, l in o.contacts_closed if b == o.target_body}
        if not closed_target:
            return WRONG_OBJECT
        if not closed_target & set(o.target_links):
            return WRONG_PART
        return SLIPPED
    # the fingers closed on nothing
    if o.tcp_offset_lateral_m < 0.015 and abs(o.tcp_offset_along_m) > 0.01:
        return DEPTH
    return MISALIGNED
