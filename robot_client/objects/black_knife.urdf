<?xml version="1.0"?>
<robot name="black knife">
  <link name="handle">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.0550 0.0000 0.0110"/><mass value="0.0319"/><inertia ixx="0.000071" ixy="0" ixz="0" iyy="0.000111" iyz="0" izz="0.000105"/></inertial>
    <visual><origin xyz="-0.0550 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1100 0.0220 0.0220"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0550 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1100 0.0220 0.0220"/></geometry></collision>
  </link>
  <link name="blade">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0650 0.0000 0.0090"/><mass value="0.0355"/><inertia ixx="0.000107" ixy="0" ixz="0" iyy="0.000170" iyz="0" izz="0.000163"/></inertial>
    <visual><origin xyz="0.0650 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0253 0.0180"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0650 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0253 0.0180"/></geometry></collision>
  </link>
  <joint name="handle_to_blade" type="fixed"><parent link="handle"/><child link="blade"/><origin xyz="0 0 0"/></joint>
</robot>
