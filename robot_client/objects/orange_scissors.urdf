<?xml version="1.0"?>
<robot name="orange scissors">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.03000 0.00000 0.00800"/><mass value="0.0516"/><inertia ixx="0.0000119" ixy="0" ixz="0" iyy="0.0000166" iyz="0" izz="0.0000262"/></inertial>
    <visual><origin xyz="-0.0300 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0600 0.0500 0.0160"/></geometry><material name="handle_mat"><color rgba="0.950 0.500 0.100 1"/></material></visual>
    <collision><origin xyz="-0.0300 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0600 0.0500 0.0160"/></geometry></collision>
  </link>
  <link name="blade">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.04500 0.00000 0.00600"/><mass value="0.1526"/><inertia ixx="0.0000060" ixy="0" ixz="0" iyy="0.0001048" iyz="0" izz="0.0001071"/></inertial>
    <visual><origin xyz="0.0450 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0180 0.0120"/></geometry><material name="blade_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0450 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0180 0.0120"/></geometry></collision>
  </link>
  <joint name="handle_to_blade" type="fixed"><parent link="handle"/><child link="blade"/><origin xyz="0 0 0"/></joint>
</robot>
