<?xml version="1.0"?>
<robot name="orange peeler">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05000 0.00000 0.00600"/><mass value="0.0284"/><inertia ixx="0.0000015" ixy="0" ixz="0" iyy="0.0000240" iyz="0" izz="0.0000248"/></inertial>
    <visual><origin xyz="-0.0500 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1000 0.0220 0.0120"/></geometry><material name="handle_mat"><color rgba="0.950 0.500 0.100 1"/></material></visual>
    <collision><origin xyz="-0.0500 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1000 0.0220 0.0120"/></geometry></collision>
  </link>
  <link name="blade">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.03192 0.00000 0.00400"/><mass value="0.0449"/><inertia ixx="0.0000051" ixy="0" ixz="0" iyy="0.0000155" iyz="0" izz="0.0000201"/></inertial>
    <visual><origin xyz="0.0250 0.0160 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0040 0.0080"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0250 0.0160 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0040 0.0080"/></geometry></collision>
    <visual><origin xyz="0.0250 -0.0160 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0040 0.0080"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0250 -0.0160 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0040 0.0080"/></geometry></collision>
    <visual><origin xyz="0.0525 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0050 0.0360 0.0080"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0525 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0050 0.0360 0.0080"/></geometry></collision>
    <visual><origin xyz="0.0250 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0450 0.0120 0.0020"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0250 0.0000 0.0040" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0450 0.0120 0.0020"/></geometry></collision>
  </link>
  <joint name="handle_to_blade" type="fixed"><parent link="handle"/><child link="blade"/><origin xyz="0 0 0"/></joint>
</robot>
