<?xml version="1.0"?>
<robot name="red mug">
  <link name="body">
    <inertial><origin xyz="0.0000 0.0000 0.0400"/><mass value="0.1357"/><inertia ixx="0.000235" ixy="0" ixz="0" iyy="0.000235" iyz="0" izz="0.000145"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.0800"/></geometry></collision>
  </link>
  <link name="handle">
    <inertial><origin xyz="0.0616 0.0000 0.0450"/><mass value="0.0158"/><inertia ixx="0.000030" ixy="0" ixz="0" iyy="0.000052" iyz="0" izz="0.000037"/></inertial>
    <visual><origin xyz="0.0740 0.0000 0.0450" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0750"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0740 0.0000 0.0450" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0750"/></geometry></collision>
    <visual><origin xyz="0.0530 0.0000 0.0765" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0530 0.0000 0.0765" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0530 0.0000 0.0135" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0530 0.0000 0.0135" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry></collision>
  </link>
  <link name="rim">
    <inertial><origin xyz="0.0000 0.0000 0.0850"/><mass value="0.0170"/><inertia ixx="0.000013" ixy="0" ixz="0" iyy="0.000013" iyz="0" izz="0.000000"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
