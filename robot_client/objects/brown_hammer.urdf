<?xml version="1.0"?>
<robot name="brown hammer">
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.11000 0.00000 0.01300"/><mass value="0.0967"/><inertia ixx="0.0000109" ixy="0" ixz="0" iyy="0.0003953" iyz="0" izz="0.0003953"/></inertial>
    <visual><origin xyz="-0.1100 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2200 0.0260 0.0260"/></geometry><material name="handle_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="-0.1100 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2200 0.0260 0.0260"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.01600 0.00000 0.01600"/><mass value="0.8842"/><inertia ixx="0.0009670" ixy="0" ixz="0" iyy="0.0001509" iyz="0" izz="0.0009670"/></inertial>
    <visual><origin xyz="0.0160 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0320 0.1100 0.0320"/></geometry><material name="head_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="0.0160 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0320 0.1100 0.0320"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
