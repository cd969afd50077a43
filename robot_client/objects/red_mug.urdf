<?xml version="1.0"?>
<robot name="red mug">
  <link name="body">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.03262"/><mass value="0.1749"/><inertia ixx="0.0001837" ixy="0" ixz="0" iyy="0.0001837" iyz="0" izz="0.0001056"/></inertial>
    <visual><origin xyz="0.0280 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0280 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0259 0.0107 0.0400" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0259 0.0107 0.0400" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0198 0.0198 0.0400" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0198 0.0198 0.0400" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0107 0.0259 0.0400" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0107 0.0259 0.0400" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0280 0.0400" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0280 0.0400" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0107 0.0259 0.0400" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0107 0.0259 0.0400" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0198 0.0198 0.0400" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0198 0.0198 0.0400" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0259 0.0107 0.0400" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0259 0.0107 0.0400" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0280 0.0000 0.0400" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0280 0.0000 0.0400" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0259 -0.0107 0.0400" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0259 -0.0107 0.0400" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0198 -0.0198 0.0400" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0198 -0.0198 0.0400" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0107 -0.0259 0.0400" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0107 -0.0259 0.0400" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0280 0.0400" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0280 0.0400" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0107 -0.0259 0.0400" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0107 -0.0259 0.0400" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0198 -0.0198 0.0400" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0198 -0.0198 0.0400" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0259 -0.0107 0.0400" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0259 -0.0107 0.0400" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0124 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0290" length="0.0060"/></geometry><material name="body_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0290" length="0.0060"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.06140 0.00000 0.04500"/><mass value="0.0570"/><inertia ixx="0.0000253" ixy="0" ixz="0" iyy="0.0000485" iyz="0" izz="0.0000245"/></inertial>
    <visual><origin xyz="0.0740 0.0000 0.0450" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0720"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0740 0.0000 0.0450" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0120 0.0720"/></geometry></collision>
    <visual><origin xyz="0.0530 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0530 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry></collision>
    <visual><origin xyz="0.0530 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0530 0.0000 0.0150" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0540 0.0120 0.0120"/></geometry></collision>
  </link>
  <link name="rim">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.08500"/><mass value="0.0175"/><inertia ixx="0.0000054" ixy="0" ixz="0" iyy="0.0000054" iyz="0" izz="0.0000106"/></inertial>
    <visual><origin xyz="0.0280 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0280 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0259 0.0107 0.0850" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0259 0.0107 0.0850" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0198 0.0198 0.0850" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0198 0.0198 0.0850" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0107 0.0259 0.0850" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0107 0.0259 0.0850" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0280 0.0850" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0280 0.0850" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0107 0.0259 0.0850" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0107 0.0259 0.0850" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0198 0.0198 0.0850" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0198 0.0198 0.0850" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0259 0.0107 0.0850" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0259 0.0107 0.0850" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0280 0.0000 0.0850" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0280 0.0000 0.0850" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0259 -0.0107 0.0850" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0259 -0.0107 0.0850" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0198 -0.0198 0.0850" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0198 -0.0198 0.0850" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0107 -0.0259 0.0850" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0107 -0.0259 0.0850" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0280 0.0850" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0280 0.0850" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0107 -0.0259 0.0850" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0107 -0.0259 0.0850" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0198 -0.0198 0.0850" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0198 -0.0198 0.0850" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0259 -0.0107 0.0850" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry><material name="rim_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0259 -0.0107 0.0850" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0040 0.0124 0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
