<?xml version="1.0"?>
<robot name="black knife">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05500 0.00000 0.01100"/><mass value="0.0572"/><inertia ixx="0.0000046" ixy="0" ixz="0" iyy="0.0000600" iyz="0" izz="0.0000600"/></inertial>
    <visual><origin xyz="-0.0550 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1100 0.0220 0.0220"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0550 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1100 0.0220 0.0220"/></geometry></collision>
  </link>
  <link name="blade">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.06500 0.00000 0.00200"/><mass value="0.1033"/><inertia ixx="0.0000056" ixy="0" ixz="0" iyy="0.0001456" iyz="0" izz="0.0001510"/></inertial>
    <visual><origin xyz="0.0650 0.0000 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0253 0.0040"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0650 0.0000 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0253 0.0040"/></geometry></collision>
  </link>
  <joint name="handle_to_blade" type="fixed"><parent link="handle"/><child link="blade"/><origin xyz="0 0 0"/></joint>
</robot>
