<?xml version="1.0"?>
<robot name="yellow tote bag">
  <link name="body">
    <contact><lateral_friction value="0.750"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.10101"/><mass value="0.2514"/><inertia ixx="0.0015458" ixy="0" ixz="0" iyy="0.0029219" iyz="0" izz="0.0016789"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2700 0.0850 0.0030"/></geometry><material name="body_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2700 0.0850 0.0030"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0410 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2700 0.0030 0.2300"/></geometry><material name="body_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0410 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2700 0.0030 0.2300"/></geometry></collision>
    <visual><origin xyz="0.0000 -0.0410 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2700 0.0030 0.2300"/></geometry><material name="body_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 -0.0410 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.2700 0.0030 0.2300"/></geometry></collision>
    <visual><origin xyz="0.1335 0.0000 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0850 0.2300"/></geometry><material name="body_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.1335 0.0000 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0850 0.2300"/></geometry></collision>
    <visual><origin xyz="-0.1335 0.0000 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0850 0.2300"/></geometry><material name="body_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="-0.1335 0.0000 0.1150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0850 0.2300"/></geometry></collision>
  </link>
  <link name="strap">
    <contact><lateral_friction value="0.750"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.27579"/><mass value="0.0233"/><inertia ixx="0.0000399" ixy="0" ixz="0" iyy="0.0000581" iyz="0" izz="0.0000489"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="yellow_tote_bag__strap_0.obj"/></geometry><material name="strap_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="yellow_tote_bag__strap_0_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="yellow_tote_bag__strap_1.obj"/></geometry><material name="strap_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="yellow_tote_bag__strap_1_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_strap" type="fixed"><parent link="body"/><child link="strap"/><origin xyz="0 0 0"/></joint>
</robot>
