"""The Panda hand's dimensions, in one place: every service, the robot client and the drawings read them here.

TCP frame (the one grasp convention, ``panda_grasptarget``): origin between the fingertips, z approach,
y closing, x = y cross z. Measured from pybullet_data's ``franka_panda/meshes/collision``: the hand body
spans x +-0.0316, y +-0.104 and z -0.131 .. -0.0466 m; each finger x +-0.0105, 0.0264 thick along y from
its inner face at +-width/2, and z -0.0466 .. +0.0072 m. Metres throughout.
"""
MAX_OPENING_M = 0.08  # the fingers' largest opening (libfranka: 80 mm)
EMPTY_GRIP_M = 0.003  # the fingers closed to less than this after a lift: the hand holds nothing (its own signal)
TCP_FROM_HAND_M = 0.105  # panda_grasptarget along the hand's z from panda_hand
FINGER_HALF_X = 0.0105  # half the finger's width across the closing axis
FINGER_THICK_Y = 0.0264  # the finger's thickness along the closing axis, from its inner face outward
FINGER_Z = (-0.0466, 0.0072)  # the finger's extent along the approach (fingertips at +0.0072)
PALM_HALF_X = 0.0316
PALM_HALF_Y = 0.104
PALM_Z = (-0.131, -0.0466)
GRIP_FORCE_N = 70.0  # continuous grip force, both fingers together (Franka Hand datasheet)
