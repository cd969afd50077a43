<?xml version="1.0"?>
<robot name="pink toothbrush">
  <link name="handle">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.0700 0.0000 0.0080"/><mass value="0.0215"/><inertia ixx="0.000074" ixy="0" ixz="0" iyy="0.000118" iyz="0" izz="0.000114"/></inertial>
    <visual><origin xyz="-0.0700 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1400 0.0160 0.0160"/></geometry><material name="handle_mat"><color rgba="0.950 0.550 0.700 1"/></material></visual>
    <collision><origin xyz="-0.0700 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1400 0.0160 0.0160"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0175 0.0000 0.0130"/><mass value="0.0076"/><inertia ixx="0.000002" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000003"/></inertial>
    <visual><origin xyz="0.0175 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0350 0.0140 0.0260"/></geometry><material name="head_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0175 0.0000 0.0130" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0350 0.0140 0.0260"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
