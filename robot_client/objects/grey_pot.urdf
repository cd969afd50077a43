<?xml version="1.0"?>
<robot name="grey pot">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.03426"/><mass value="0.5646"/><inertia ixx="0.0020542" ixy="0" ixz="0" iyy="0.0020542" iyz="0" izz="0.0027195"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="grey_pot__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="grey_pot__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.07300"/><mass value="0.0285"/><inertia ixx="0.0001327" ixy="0" ixz="0" iyy="0.0000133" iyz="0" izz="0.0001452"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="grey_pot__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="grey_pot__handle_0_collision.obj"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="grey_pot__handle_1.obj"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="grey_pot__handle_1_collision.obj"/></geometry></collision>
  </link>
  <link name="lid">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.09700"/><mass value="0.2488"/><inertia ixx="0.0006574" ixy="0" ixz="0" iyy="0.0006574" iyz="0" izz="0.0013141"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0970" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0890" length="0.0040"/></geometry><material name="lid_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0970" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0890" length="0.0040"/></geometry></collision>
  </link>
  <link name="knob">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.11000"/><mass value="0.0146"/><inertia ixx="0.0000015" ixy="0" ixz="0" iyy="0.0000015" iyz="0" izz="0.0000019"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1100" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0140" length="0.0220"/></geometry><material name="knob_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1100" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0140" length="0.0220"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_lid" type="fixed"><parent link="body"/><child link="lid"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_knob" type="fixed"><parent link="body"/><child link="knob"/><origin xyz="0 0 0"/></joint>
</robot>
