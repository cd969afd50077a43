<?xml version="1.0"?>
<robot name="green wine bottle">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.10635"/><mass value="0.8766"/><inertia ixx="0.0048571" ixy="0" ixz="0" iyy="0.0048571" iyz="0" izz="0.0007786"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_wine_bottle__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_wine_bottle__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="neck">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.26500"/><mass value="0.1079"/><inertia ixx="0.0000517" ixy="0" ixz="0" iyy="0.0000517" iyz="0" izz="0.0000153"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_wine_bottle__neck_0.obj"/></geometry><material name="neck_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_wine_bottle__neck_0_collision.obj"/></geometry></collision>
  </link>
  <link name="cork">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.31100"/><mass value="0.0065"/><inertia ixx="0.0000006" ixy="0" ixz="0" iyy="0.0000006" iyz="0" izz="0.0000006"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.3110" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0120" length="0.0220"/></geometry><material name="cork_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.3110" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0120" length="0.0220"/></geometry></collision>
  </link>
  <joint name="body_to_neck" type="fixed"><parent link="body"/><child link="neck"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_cork" type="fixed"><parent link="body"/><child link="cork"/><origin xyz="0 0 0"/></joint>
</robot>
