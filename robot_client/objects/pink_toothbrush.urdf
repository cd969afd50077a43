<?xml version="1.0"?>
<robot name="pink toothbrush">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.07000 0.00000 0.00800"/><mass value="0.0385"/><inertia ixx="0.0000016" ixy="0" ixz="0" iyy="0.0000638" iyz="0" izz="0.0000638"/></inertial>
    <visual><origin xyz="-0.0700 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1400 0.0160 0.0160"/></geometry><material name="handle_mat"><color rgba="0.950 0.550 0.700 1"/></material></visual>
    <collision><origin xyz="-0.0700 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1400 0.0160 0.0160"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.01750 0.00000 0.01300"/><mass value="0.0050"/><inertia ixx="0.0000004" ixy="0" ixz="0" iyy="0.0000008" iyz="0" izz="0.0000006"/></inertial>
    <visual><origin xyz="0.0175 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0350 0.0140 0.0260"/></geometry><material name="head_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0175 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0350 0.0140 0.0260"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
