<?xml version="1.0"?>
<robot name="silver tongs">
  <link name="handle">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.07677 0.00000 0.00800"/><mass value="0.2040"/><inertia ixx="0.0000167" ixy="0" ixz="0" iyy="0.0004051" iyz="0" izz="0.0004131"/></inertial>
    <visual><origin xyz="-0.0650 0.0110 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry><material name="handle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0650 0.0110 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry></collision>
    <visual><origin xyz="-0.0650 -0.0110 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry><material name="handle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0650 -0.0110 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry></collision>
    <visual><origin xyz="-0.1240 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0270 0.0160"/></geometry><material name="handle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.1240 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0270 0.0160"/></geometry></collision>
  </link>
  <link name="tips">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.06500 0.00000 0.00800"/><mass value="0.0224"/><inertia ixx="0.0000036" ixy="0" ixz="0" iyy="0.0000320" iyz="0" izz="0.0000346"/></inertial>
    <visual><origin xyz="0.0650 0.0180 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry><material name="tips_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0650 0.0180 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry></collision>
    <visual><origin xyz="0.0650 -0.0180 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry><material name="tips_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0650 -0.0180 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0050 0.0160"/></geometry></collision>
  </link>
  <joint name="handle_to_tips" type="fixed"><parent link="handle"/><child link="tips"/><origin xyz="0 0 0"/></joint>
</robot>
