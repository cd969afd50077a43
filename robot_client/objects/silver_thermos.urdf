<?xml version="1.0"?>
<robot name="silver thermos">
  <link name="body">
    <contact><lateral_friction value="0.750"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.10750"/><mass value="0.1151"/><inertia ixx="0.0004904" ixy="0" ixz="0" iyy="0.0004904" iyz="0" izz="0.0000940"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_thermos__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_thermos__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="neck">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.22500"/><mass value="0.0475"/><inertia ixx="0.0000140" ixy="0" ixz="0" iyy="0.0000140" iyz="0" izz="0.0000248"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_thermos__neck_0.obj"/></geometry><material name="neck_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_thermos__neck_0_collision.obj"/></geometry></collision>
  </link>
  <link name="cap">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.26000"/><mass value="0.1250"/><inertia ixx="0.0000571" ixy="0" ixz="0" iyy="0.0000571" iyz="0" izz="0.0000621"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_thermos__cap_0.obj"/></geometry><material name="cap_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_thermos__cap_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_neck" type="fixed"><parent link="body"/><child link="neck"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_cap" type="fixed"><parent link="body"/><child link="cap"/><origin xyz="0 0 0"/></joint>
</robot>
