<?xml version="1.0"?>
<robot name="white soap dispenser">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.05477"/><mass value="0.3654"/><inertia ixx="0.0006510" ixy="0" ixz="0" iyy="0.0006510" iyz="0" izz="0.0002653"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_soap_dispenser__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_soap_dispenser__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="pump">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.14811"/><mass value="0.0203"/><inertia ixx="0.0000071" ixy="0" ixz="0" iyy="0.0000071" iyz="0" izz="0.0000035"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1350" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0090" length="0.0300"/></geometry><material name="pump_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1350" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0090" length="0.0300"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.1570" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0160" length="0.0140"/></geometry><material name="pump_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1570" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0160" length="0.0140"/></geometry></collision>
  </link>
  <link name="nozzle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.02800 0.00000 0.15900"/><mass value="0.0052"/><inertia ixx="0.0000001" ixy="0" ixz="0" iyy="0.0000007" iyz="0" izz="0.0000007"/></inertial>
    <visual><origin xyz="-0.0280 0.0000 0.1590" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0120 0.0100"/></geometry><material name="nozzle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0280 0.0000 0.1590" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0400 0.0120 0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_pump" type="fixed"><parent link="body"/><child link="pump"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_nozzle" type="fixed"><parent link="body"/><child link="nozzle"/><origin xyz="0 0 0"/></joint>
</robot>
