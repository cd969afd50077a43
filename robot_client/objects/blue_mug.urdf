<?xml version="1.0"?>
<robot name="blue mug">
  <link name="body">
    <inertial><origin xyz="0.0000 0.0000 0.0425"/><mass value="0.1852"/><inertia ixx="0.000362" ixy="0" ixz="0" iyy="0.000362" iyz="0" izz="0.000223"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0425" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0340" length="0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0425" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0340" length="0.0850"/></geometry></collision>
  </link>
  <link name="handle">
    <inertial><origin xyz="0.0625 0.0000 0.0475"/><mass value="0.0149"/><inertia ixx="0.000027" ixy="0" ixz="0" iyy="0.000048" iyz="0" izz="0.000034"/></inertial>
    <visual><origin xyz="0.0730 0.0000 0.0475" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0750"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0730 0.0000 0.0475" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0750"/></geometry></collision>
    <visual><origin xyz="0.0545 0.0000 0.0790" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0545 0.0000 0.0790" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0545 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0545 0.0000 0.0160" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry></collision>
  </link>
  <link name="rim">
    <inertial><origin xyz="0.0000 0.0000 0.0900"/><mass value="0.0218"/><inertia ixx="0.000018" ixy="0" ixz="0" iyy="0.000018" iyz="0" izz="0.000000"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0900" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0340" length="0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0900" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0340" length="0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
