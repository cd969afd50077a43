<?xml version="1.0"?>
<robot name="black flashlight">
  <link name="barrel">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.02500"/><mass value="0.0338"/><inertia ixx="0.0000058" ixy="0" ixz="0" iyy="0.0000434" iyz="0" izz="0.0000434"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0160" length="0.1200"/></geometry><material name="barrel_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0250" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0160" length="0.1200"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.08451 -0.00000 0.02500"/><mass value="0.0242"/><inertia ixx="0.0000101" ixy="0" ixz="0" iyy="0.0000099" iyz="0" izz="0.0000099"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_flashlight__head_0.obj"/></geometry><material name="head_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="black_flashlight__head_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="barrel_to_head" type="fixed"><parent link="barrel"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
