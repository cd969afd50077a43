<?xml version="1.0"?>
<robot name="grey ladle">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.09000 0.00000 0.00900"/><mass value="0.0697"/><inertia ixx="0.0000042" ixy="0" ixz="0" iyy="0.0001900" iyz="0" izz="0.0001904"/></inertial>
    <visual><origin xyz="-0.0900 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1800 0.0200 0.0180"/></geometry><material name="handle_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="-0.0900 0.0000 0.0090" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1800 0.0200 0.0180"/></geometry></collision>
  </link>
  <link name="bowl">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.03500 0.00000 0.02000"/><mass value="0.1655"/><inertia ixx="0.0000896" ixy="0" ixz="0" iyy="0.0000896" iyz="0" izz="0.0001351"/></inertial>
    <visual><origin xyz="0.0350 0.0000 0.0200" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0350" length="0.0400"/></geometry><material name="bowl_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="0.0350 0.0000 0.0200" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0350" length="0.0400"/></geometry></collision>
  </link>
  <joint name="handle_to_bowl" type="fixed"><parent link="handle"/><child link="bowl"/><origin xyz="0 0 0"/></joint>
</robot>
