<?xml version="1.0"?>
<robot name="green spatula">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.08000 0.00000 0.01100"/><mass value="0.0832"/><inertia ixx="0.0000067" ixy="0" ixz="0" iyy="0.0001810" iyz="0" izz="0.0001810"/></inertial>
    <visual><origin xyz="-0.0800 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1600 0.0220 0.0220"/></geometry><material name="handle_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="-0.0800 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1600 0.0220 0.0220"/></geometry></collision>
  </link>
  <link name="flipper">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.04500 0.00000 0.00600"/><mass value="0.0813"/><inertia ixx="0.0000342" ixy="0" ixz="0" iyy="0.0000558" iyz="0" izz="0.0000880"/></inertial>
    <visual><origin xyz="0.0450 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0700 0.0120"/></geometry><material name="flipper_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0450 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0700 0.0120"/></geometry></collision>
  </link>
  <joint name="handle_to_flipper" type="fixed"><parent link="handle"/><child link="flipper"/><origin xyz="0 0 0"/></joint>
</robot>
