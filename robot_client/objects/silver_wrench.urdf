<?xml version="1.0"?>
<robot name="silver wrench">
  <link name="handle">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.07500 0.00000 0.00450"/><mass value="0.2331"/><inertia ixx="0.0000110" ixy="0" ixz="0" iyy="0.0004387" iyz="0" izz="0.0004466"/></inertial>
    <visual><origin xyz="-0.0750 0.0000 0.0045" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1500 0.0220 0.0090"/></geometry><material name="handle_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="-0.0750 0.0000 0.0045" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1500 0.0220 0.0090"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.02000 0.00000 0.00450"/><mass value="0.1413"/><inertia ixx="0.0000304" ixy="0" ixz="0" iyy="0.0000198" iyz="0" izz="0.0000483"/></inertial>
    <visual><origin xyz="0.0200 0.0000 0.0045" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0500 0.0090"/></geometry><material name="head_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0200 0.0000 0.0045" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0500 0.0090"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
