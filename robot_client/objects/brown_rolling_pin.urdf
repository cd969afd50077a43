<?xml version="1.0"?>
<robot name="brown rolling pin">
  <link name="roller">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.02700"/><mass value="0.3424"/><inertia ixx="0.0001664" ixy="0" ixz="0" iyy="0.0015926" iyz="0" izz="0.0015926"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0270" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0270" length="0.2300"/></geometry><material name="roller_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0270" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0270" length="0.2300"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.02700"/><mass value="0.0470"/><inertia ixx="0.0000045" ixy="0" ixz="0" iyy="0.0005986" iyz="0" izz="0.0005986"/></inertial>
    <visual><origin xyz="0.1550 0.0000 0.0270" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.0800"/></geometry><material name="handle_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.1550 0.0000 0.0270" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.0800"/></geometry></collision>
    <visual><origin xyz="-0.1550 0.0000 0.0270" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.0800"/></geometry><material name="handle_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.1550 0.0000 0.0270" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.0800"/></geometry></collision>
  </link>
  <joint name="roller_to_handle" type="fixed"><parent link="roller"/><child link="handle"/><origin xyz="0 0 0"/></joint>
</robot>
