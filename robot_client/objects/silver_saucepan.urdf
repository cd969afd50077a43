<?xml version="1.0"?>
<robot name="silver saucepan">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.02145"/><mass value="0.3243"/><inertia ixx="0.0007117" ixy="0" ixz="0" iyy="0.0007117" iyz="0" izz="0.0010592"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_saucepan__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_saucepan__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.14350 0.00000 0.05650"/><mass value="0.0633"/><inertia ixx="0.0000051" ixy="0" ixz="0" iyy="0.0001294" iyz="0" izz="0.0001294"/></inertial>
    <visual><origin xyz="0.1435 0.0000 0.0565" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0110" length="0.1550"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.1435 0.0000 0.0565" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0110" length="0.1550"/></geometry></collision>
  </link>
  <link name="rim">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.06750"/><mass value="0.0368"/><inertia ixx="0.0000605" ixy="0" ixz="0" iyy="0.0000605" iyz="0" izz="0.0001204"/></inertial>
    <visual><origin xyz="0.0685 0.0000 0.0675" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0685 0.0000 0.0675" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0662 0.0177 0.0675" rpy="0.0000 0.0000 0.2618"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0662 0.0177 0.0675" rpy="0.0000 0.0000 0.2618"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0593 0.0342 0.0675" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0593 0.0342 0.0675" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0484 0.0484 0.0675" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0484 0.0484 0.0675" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0343 0.0593 0.0675" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0343 0.0593 0.0675" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0177 0.0662 0.0675" rpy="0.0000 0.0000 1.3090"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0177 0.0662 0.0675" rpy="0.0000 0.0000 1.3090"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0685 0.0675" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0685 0.0675" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0177 0.0662 0.0675" rpy="0.0000 0.0000 1.8326"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0177 0.0662 0.0675" rpy="0.0000 0.0000 1.8326"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0342 0.0593 0.0675" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0342 0.0593 0.0675" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0484 0.0484 0.0675" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0484 0.0484 0.0675" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0593 0.0342 0.0675" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0593 0.0342 0.0675" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0662 0.0177 0.0675" rpy="0.0000 0.0000 2.8798"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0662 0.0177 0.0675" rpy="0.0000 0.0000 2.8798"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0685 0.0000 0.0675" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0685 0.0000 0.0675" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0662 -0.0177 0.0675" rpy="0.0000 0.0000 3.4034"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0662 -0.0177 0.0675" rpy="0.0000 0.0000 3.4034"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0593 -0.0342 0.0675" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0593 -0.0342 0.0675" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0484 -0.0484 0.0675" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0484 -0.0484 0.0675" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0343 -0.0593 0.0675" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0343 -0.0593 0.0675" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0177 -0.0662 0.0675" rpy="0.0000 0.0000 4.4506"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0177 -0.0662 0.0675" rpy="0.0000 0.0000 4.4506"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0685 0.0675" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0685 0.0675" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0177 -0.0662 0.0675" rpy="0.0000 0.0000 4.9742"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0177 -0.0662 0.0675" rpy="0.0000 0.0000 4.9742"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0343 -0.0593 0.0675" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0343 -0.0593 0.0675" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0484 -0.0484 0.0675" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0484 -0.0484 0.0675" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0593 -0.0343 0.0675" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0593 -0.0343 0.0675" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0662 -0.0177 0.0675" rpy="0.0000 0.0000 6.0214"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry><material name="rim_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0662 -0.0177 0.0675" rpy="0.0000 0.0000 6.0214"/><geometry><box size="0.0030 0.0189 0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
