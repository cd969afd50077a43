<?xml version="1.0"?>
<robot name="white teapot">
  <link name="body">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.04277"/><mass value="0.4024"/><inertia ixx="0.0011305" ixy="0" ixz="0" iyy="0.0011305" iyz="0" izz="0.0012223"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_teapot__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_teapot__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.07719 0.00000 0.05775"/><mass value="0.0455"/><inertia ixx="0.0000241" ixy="0" ixz="0" iyy="0.0000323" iyz="0" izz="0.0000101"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_teapot__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_teapot__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="spout">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.07945 -0.00000 0.05732"/><mass value="0.0380"/><inertia ixx="0.0000174" ixy="0" ixz="0" iyy="0.0000291" iyz="0" izz="0.0000153"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_teapot__spout_0.obj"/></geometry><material name="spout_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_teapot__spout_0_collision.obj"/></geometry></collision>
  </link>
  <link name="lid">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.10800"/><mass value="0.0950"/><inertia ixx="0.0000729" ixy="0" ixz="0" iyy="0.0000729" iyz="0" izz="0.0001452"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1080" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0479" length="0.0060"/></geometry><material name="lid_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1080" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0479" length="0.0060"/></geometry></collision>
  </link>
  <link name="knob">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.11900"/><mass value="0.0159"/><inertia ixx="0.0000011" ixy="0" ixz="0" iyy="0.0000011" iyz="0" izz="0.0000015"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1190" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0120" length="0.0160"/></geometry><material name="knob_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1190" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0120" length="0.0160"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_spout" type="fixed"><parent link="body"/><child link="spout"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_lid" type="fixed"><parent link="body"/><child link="lid"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_knob" type="fixed"><parent link="body"/><child link="knob"/><origin xyz="0 0 0"/></joint>
</robot>
