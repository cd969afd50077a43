<?xml version="1.0"?>
<robot name="blue mug">
  <link name="body">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.03413"/><mass value="0.2130"/><inertia ixx="0.0002663" ixy="0" ixz="0" iyy="0.0002663" iyz="0" izz="0.0001651"/></inertial>
    <visual><origin xyz="0.0320 0.0000 0.0425" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0320 0.0000 0.0425" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0296 0.0122 0.0425" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0296 0.0122 0.0425" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0226 0.0226 0.0425" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0226 0.0226 0.0425" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0122 0.0296 0.0425" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0122 0.0296 0.0425" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0320 0.0425" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0320 0.0425" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0122 0.0296 0.0425" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0122 0.0296 0.0425" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0226 0.0226 0.0425" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0226 0.0226 0.0425" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0296 0.0122 0.0425" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0296 0.0122 0.0425" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0320 0.0000 0.0425" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0320 0.0000 0.0425" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0296 -0.0122 0.0425" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0296 -0.0122 0.0425" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0226 -0.0226 0.0425" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0226 -0.0226 0.0425" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0122 -0.0296 0.0425" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0122 -0.0296 0.0425" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0320 0.0425" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0320 0.0425" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0122 -0.0296 0.0425" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0122 -0.0296 0.0425" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0226 -0.0226 0.0425" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0226 -0.0226 0.0425" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0296 -0.0122 0.0425" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0296 -0.0122 0.0425" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0140 0.0850"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0330" length="0.0060"/></geometry><material name="body_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0330" length="0.0060"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.06258 0.00000 0.04750"/><mass value="0.0551"/><inertia ixx="0.0000272" ixy="0" ixz="0" iyy="0.0000460" iyz="0" izz="0.0000202"/></inertial>
    <visual><origin xyz="0.0730 0.0000 0.0475" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0760"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0730 0.0000 0.0475" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0760"/></geometry></collision>
    <visual><origin xyz="0.0545 0.0000 0.0795" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0545 0.0000 0.0795" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0545 0.0000 0.0155" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0545 0.0000 0.0155" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0490 0.0120 0.0120"/></geometry></collision>
  </link>
  <link name="rim">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.09000"/><mass value="0.0197"/><inertia ixx="0.0000078" ixy="0" ixz="0" iyy="0.0000078" iyz="0" izz="0.0000153"/></inertial>
    <visual><origin xyz="0.0320 0.0000 0.0900" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0320 0.0000 0.0900" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0296 0.0122 0.0900" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0296 0.0122 0.0900" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0226 0.0226 0.0900" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0226 0.0226 0.0900" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0122 0.0296 0.0900" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0122 0.0296 0.0900" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0320 0.0900" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0320 0.0900" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0122 0.0296 0.0900" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0122 0.0296 0.0900" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0226 0.0226 0.0900" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0226 0.0226 0.0900" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0296 0.0122 0.0900" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0296 0.0122 0.0900" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0320 0.0000 0.0900" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0320 0.0000 0.0900" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0296 -0.0122 0.0900" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0296 -0.0122 0.0900" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0226 -0.0226 0.0900" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0226 -0.0226 0.0900" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0122 -0.0296 0.0900" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0122 -0.0296 0.0900" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0320 0.0900" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0320 0.0900" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0122 -0.0296 0.0900" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0122 -0.0296 0.0900" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0226 -0.0226 0.0900" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0226 -0.0226 0.0900" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0296 -0.0122 0.0900" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0296 -0.0122 0.0900" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0140 0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
