<?xml version="1.0"?>
<robot name="black whisk">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.06250 0.00000 0.02800"/><mass value="0.0608"/><inertia ixx="0.0000058" ixy="0" ixz="0" iyy="0.0000821" iyz="0" izz="0.0000821"/></inertial>
    <visual><origin xyz="-0.0625 0.0000 0.0280" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.1250"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0625 0.0000 0.0280" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.1250"/></geometry></collision>
  </link>
  <link name="wires">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.06024 0.00000 0.02800"/><mass value="0.0464"/><inertia ixx="0.0000239" ixy="0" ixz="0" iyy="0.0000867" iyz="0" izz="0.0000900"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_0.obj"/></geometry><material name="wires_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_0_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_1.obj"/></geometry><material name="wires_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_1_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_2.obj"/></geometry><material name="wires_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_2_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_3.obj"/></geometry><material name="wires_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_3_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_4.obj"/></geometry><material name="wires_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_4_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_5.obj"/></geometry><material name="wires_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_whisk__wires_5_collision.obj"/></geometry></collision>
  </link>
  <joint name="handle_to_wires" type="fixed"><parent link="handle"/><child link="wires"/><origin xyz="0 0 0"/></joint>
</robot>
