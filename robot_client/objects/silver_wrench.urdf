<?xml version="1.0"?>
<robot name="silver wrench">
  <link name="handle">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.0750 0.0000 0.0090"/><mass value="0.0356"/><inertia ixx="0.000142" ixy="0" ixz="0" iyy="0.000225" iyz="0" izz="0.000217"/></inertial>
    <visual><origin xyz="-0.0750 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1500 0.0220 0.0180"/></geometry><material name="handle_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="-0.0750 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1500 0.0220 0.0180"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0200 0.0000 0.0090"/><mass value="0.0216"/><inertia ixx="0.000011" ixy="0" ixz="0" iyy="0.000015" iyz="0" izz="0.000013"/></inertial>
    <visual><origin xyz="0.0200 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0500 0.0180"/></geometry><material name="head_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0200 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0500 0.0180"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
