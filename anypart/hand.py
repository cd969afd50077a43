"""The Panda hand's dimensions, in one place: every service, the robot client and the drawings read them here.

TCP frame (the one grasp convention, ``panda_grasptarget``): origin between the fingertips, z approach,
y closing, x = y cross z. Measured from pybullet_data's ``franka_panda/meshes/collision``: the hand body
spans x +-0.0316, y +-0.104 and z -0.131 .. -0.0466 m, and a plate narrower across the fingers (the rails the
fingers slide on) stands 7.6 mm out of it toward them, x +-0.0184, y -0.104 .. 0.1004, z -0.0466 .. -0.039 m
(``hand.obj``'s vertices reach 0.0660 m along the hand's z; the TCP lies at 0.105); each finger x +-0.0105,
0.0264 thick along y from its inner face at +-width/2, and z -0.0466 .. +0.0072 m; the finger's outer face tapers
from 0.018 m above its root (TCP z -0.0286) to 0.0143 m thick at the tip (sections of ``finger.obj`` every 4 mm:
26.3, 25.3, 24.3, 23.1, 21.8, 20.6, 19.3, 18.0, 16.8, 15.5 mm from local z 0.018 to 0.050). Metres throughout.
"""
import numpy as np

MAX_OPENING_M = 0.08  # the fingers' largest opening (libfranka: 80 mm)
EMPTY_GRIP_M = 0.003  # the fingers closed to less than this after a lift: the hand holds nothing (its own signal)
TCP_FROM_HAND_M = 0.105  # panda_grasptarget along the hand's z from panda_hand
FINGER_HALF_X = 0.0105  # half the finger's width across the closing axis
FINGER_THICK_Y = 0.0264  # the finger's thickness along the closing axis, from its inner face outward
FINGER_Z = (-0.0466, 0.0072)  # the finger's extent along the approach (fingertips at +0.0072)
FINGER_TIP_THICK_Y = 0.0143  # the finger's thickness at its tip (the outer face tapers toward it)
FINGER_TAPER_FROM_Z = -0.0286  # TCP z where the taper starts (closer to the palm the finger is FINGER_THICK_Y)
PALM_HALF_X = 0.0316
PALM_HALF_Y = 0.104
PALM_Z = (-0.131, -0.0466)
PALM_PLATE_HALF_X = 0.0184  # the finger rails' plate on the palm's face: half its width across the closing axis
PALM_PLATE_Z = (-0.0466, -0.039)  # ... its extent along the approach (it spans the palm's length, PALM_HALF_Y)
GRIP_FORCE_N = 70.0  # continuous grip force, both fingers together (Franka Hand datasheet)
# effective radius of the pads' torsional friction in the simulated hand, m: the torque about the closing axis the
# two pads hold is friction x grip force x this (fitted by `anypart bench hand`: docs/results/hand/hand.json)
PAD_TORSION_RADIUS_M = 0.0089
# the lowest object friction the world's materials have (anypart.robot.objects.parts): torques are judged at it
LOWEST_OBJECT_FRICTION = 0.4


def finger_thickness_y(z_m):
    """The finger's thickness along the closing axis (m) at TCP-frame heights ``z_m`` (any shape): FINGER_THICK_Y
    toward the palm, tapering linearly to FINGER_TIP_THICK_Y at the tip (the collision mesh's outer face)."""
    z = np.asarray(z_m)
    slope = (FINGER_THICK_Y - FINGER_TIP_THICK_Y) / (FINGER_Z[1] - FINGER_TAPER_FROM_Z)
    # closed form in the input's dtype (float32 on the planner's hot path), clamped to the finger's extent
    return FINGER_THICK_Y - slope * np.clip(z - FINGER_TAPER_FROM_Z, 0.0, FINGER_Z[1] - FINGER_TAPER_FROM_Z)
