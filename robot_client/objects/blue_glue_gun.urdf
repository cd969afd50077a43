<?xml version="1.0"?>
<robot name="blue glue gun">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.10000"/><mass value="0.0594"/><inertia ixx="0.0000158" ixy="0" ixz="0" iyy="0.0000981" iyz="0" izz="0.0000981"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1000" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0200" length="0.1350"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1000" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0200" length="0.1350"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.03000 0.00000 0.04500"/><mass value="0.0246"/><inertia ixx="0.0000180" ixy="0" ixz="0" iyy="0.0000184" iyz="0" izz="0.0000032"/></inertial>
    <visual><origin xyz="-0.0300 0.0000 0.0450" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0300 0.0260 0.0900"/></geometry><material name="handle_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0300 0.0000 0.0450" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0300 0.0260 0.0900"/></geometry></collision>
  </link>
  <link name="trigger">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00300 0.00000 0.07000"/><mass value="0.0050"/><inertia ixx="0.0000004" ixy="0" ixz="0" iyy="0.0000004" iyz="0" izz="0.0000001"/></inertial>
    <visual><origin xyz="-0.0030 0.0000 0.0700" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0300"/></geometry><material name="trigger_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0030 0.0000 0.0700" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0300"/></geometry></collision>
  </link>
  <link name="nozzle">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.07946 0.00000 0.09701"/><mass value="0.0108"/><inertia ixx="0.0000008" ixy="0" ixz="0" iyy="0.0000023" iyz="0" izz="0.0000022"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="blue_glue_gun__nozzle_0.obj"/></geometry><material name="nozzle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="blue_glue_gun__nozzle_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_trigger" type="fixed"><parent link="body"/><child link="trigger"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_nozzle" type="fixed"><parent link="body"/><child link="nozzle"/><origin xyz="0 0 0"/></joint>
</robot>
