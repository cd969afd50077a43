<?xml version="1.0"?>
<robot name="silver fork">
  <link name="handle">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05750 0.00000 0.00250"/><mass value="0.0632"/><inertia ixx="0.0000012" ixy="0" ixz="0" iyy="0.0000698" iyz="0" izz="0.0000707"/></inertial>
    <visual><origin xyz="-0.0575 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1150 0.0140 0.0050"/></geometry><material name="handle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0575 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1150 0.0140 0.0050"/></geometry></collision>
  </link>
  <link name="tines">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.02362 0.00000 0.00150"/><mass value="0.0214"/><inertia ixx="0.0000011" ixy="0" ixz="0" iyy="0.0000066" iyz="0" izz="0.0000077"/></inertial>
    <visual><origin xyz="0.0070 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0140 0.0250 0.0030"/></geometry><material name="tines_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0070 0.0000 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0140 0.0250 0.0030"/></geometry></collision>
    <visual><origin xyz="0.0340 -0.0108 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry><material name="tines_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0340 -0.0108 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry></collision>
    <visual><origin xyz="0.0340 -0.0036 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry><material name="tines_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0340 -0.0036 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry></collision>
    <visual><origin xyz="0.0340 0.0036 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry><material name="tines_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0340 0.0036 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry></collision>
    <visual><origin xyz="0.0340 0.0108 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry><material name="tines_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0340 0.0108 0.0015" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0035 0.0030"/></geometry></collision>
  </link>
  <joint name="handle_to_tines" type="fixed"><parent link="handle"/><child link="tines"/><origin xyz="0 0 0"/></joint>
</robot>
