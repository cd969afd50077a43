<?xml version="1.0"?>
<robot name="pink hair dryer">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.12500"/><mass value="0.2155"/><inertia ixx="0.0001760" ixy="0" ixz="0" iyy="0.0005478" iyz="0" izz="0.0005478"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1250" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0350" length="0.1600"/></geometry><material name="body_mat"><color rgba="0.950 0.550 0.700 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1250" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0350" length="0.1600"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.02000 0.00000 0.05000"/><mass value="0.0381"/><inertia ixx="0.0000354" ixy="0" ixz="0" iyy="0.0000350" iyz="0" izz="0.0000069"/></inertial>
    <visual><origin xyz="-0.0200 0.0000 0.0500" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0320 0.0340 0.1000"/></geometry><material name="handle_mat"><color rgba="0.950 0.550 0.700 1"/></material></visual>
    <collision><origin xyz="-0.0200 0.0000 0.0500" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0320 0.0340 0.1000"/></geometry></collision>
  </link>
  <link name="nozzle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.09986 0.00000 0.12500"/><mass value="0.0803"/><inertia ixx="0.0000399" ixy="0" ixz="0" iyy="0.0000359" iyz="0" izz="0.0000379"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="pink_hair_dryer__nozzle_0.obj"/></geometry><material name="nozzle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="pink_hair_dryer__nozzle_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_nozzle" type="fixed"><parent link="body"/><child link="nozzle"/><origin xyz="0 0 0"/></joint>
</robot>
