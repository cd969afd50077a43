<?xml version="1.0"?>
<robot name="red bucket">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.05926"/><mass value="0.3209"/><inertia ixx="0.0017672" ixy="0" ixz="0" iyy="0.0017672" iyz="0" izz="0.0020340"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="red_bucket__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="red_bucket__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.18664"/><mass value="0.1314"/><inertia ixx="0.0001203" ixy="0" ixz="0" iyy="0.0006092" iyz="0" izz="0.0004906"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="red_bucket__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="red_bucket__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="rim">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.14900"/><mass value="0.0590"/><inertia ixx="0.0002036" ixy="0" ixz="0" iyy="0.0002036" iyz="0" izz="0.0004058"/></inertial>
    <visual><origin xyz="0.0980 0.0000 0.1490" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0980 0.0000 0.1490" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0947 0.0254 0.1490" rpy="0.0000 0.0000 0.2618"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0947 0.0254 0.1490" rpy="0.0000 0.0000 0.2618"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0849 0.0490 0.1490" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0849 0.0490 0.1490" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0693 0.0693 0.1490" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0693 0.0693 0.1490" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0490 0.0849 0.1490" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0490 0.0849 0.1490" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0254 0.0947 0.1490" rpy="0.0000 0.0000 1.3090"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0254 0.0947 0.1490" rpy="0.0000 0.0000 1.3090"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0980 0.1490" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0980 0.1490" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0254 0.0947 0.1490" rpy="0.0000 0.0000 1.8326"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0254 0.0947 0.1490" rpy="0.0000 0.0000 1.8326"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0490 0.0849 0.1490" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0490 0.0849 0.1490" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0693 0.0693 0.1490" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0693 0.0693 0.1490" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0849 0.0490 0.1490" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0849 0.0490 0.1490" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0947 0.0254 0.1490" rpy="0.0000 0.0000 2.8798"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0947 0.0254 0.1490" rpy="0.0000 0.0000 2.8798"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0980 0.0000 0.1490" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0980 0.0000 0.1490" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0947 -0.0254 0.1490" rpy="0.0000 0.0000 3.4034"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0947 -0.0254 0.1490" rpy="0.0000 0.0000 3.4034"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0849 -0.0490 0.1490" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0849 -0.0490 0.1490" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0693 -0.0693 0.1490" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0693 -0.0693 0.1490" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0490 -0.0849 0.1490" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0490 -0.0849 0.1490" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0254 -0.0947 0.1490" rpy="0.0000 0.0000 4.4506"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0254 -0.0947 0.1490" rpy="0.0000 0.0000 4.4506"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0980 0.1490" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0980 0.1490" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0254 -0.0947 0.1490" rpy="0.0000 0.0000 4.9742"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0254 -0.0947 0.1490" rpy="0.0000 0.0000 4.9742"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0490 -0.0849 0.1490" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0490 -0.0849 0.1490" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0693 -0.0693 0.1490" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0693 -0.0693 0.1490" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0849 -0.0490 0.1490" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0849 -0.0490 0.1490" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0947 -0.0254 0.1490" rpy="0.0000 0.0000 6.0214"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0947 -0.0254 0.1490" rpy="0.0000 0.0000 6.0214"/><geometry><box size="0.0070 0.0272 0.0120"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
