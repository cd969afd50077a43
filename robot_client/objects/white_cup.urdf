<?xml version="1.0"?>
<robot name="white cup">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.03003"/><mass value="0.0770"/><inertia ixx="0.0000922" ixy="0" ixz="0" iyy="0.0000922" iyz="0" izz="0.0000562"/></inertial>
    <visual><origin xyz="0.0315 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0315 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0291 0.0121 0.0400" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0291 0.0121 0.0400" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0223 0.0223 0.0400" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0223 0.0223 0.0400" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0121 0.0291 0.0400" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0121 0.0291 0.0400" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0315 0.0400" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0315 0.0400" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0121 0.0291 0.0400" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0121 0.0291 0.0400" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0223 0.0223 0.0400" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0223 0.0223 0.0400" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0291 0.0121 0.0400" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0291 0.0121 0.0400" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0315 0.0000 0.0400" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0315 0.0000 0.0400" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0291 -0.0121 0.0400" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0291 -0.0121 0.0400" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0223 -0.0223 0.0400" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0223 -0.0223 0.0400" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0121 -0.0291 0.0400" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0121 -0.0291 0.0400" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0315 0.0400" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0315 0.0400" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0121 -0.0291 0.0400" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0121 -0.0291 0.0400" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0223 -0.0223 0.0400" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0223 -0.0223 0.0400" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0291 -0.0121 0.0400" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0291 -0.0121 0.0400" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0030 0.0136 0.0800"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0320" length="0.0060"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0320" length="0.0060"/></geometry></collision>
  </link>
  <link name="rim">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.08500"/><mass value="0.0070"/><inertia ixx="0.0000026" ixy="0" ixz="0" iyy="0.0000026" iyz="0" izz="0.0000051"/></inertial>
    <visual><origin xyz="0.0315 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0315 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0291 0.0121 0.0850" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0291 0.0121 0.0850" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0223 0.0223 0.0850" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0223 0.0223 0.0850" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0121 0.0291 0.0850" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0121 0.0291 0.0850" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0315 0.0850" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0315 0.0850" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0121 0.0291 0.0850" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0121 0.0291 0.0850" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0223 0.0223 0.0850" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0223 0.0223 0.0850" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0291 0.0121 0.0850" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0291 0.0121 0.0850" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0315 0.0000 0.0850" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0315 0.0000 0.0850" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0291 -0.0121 0.0850" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0291 -0.0121 0.0850" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0223 -0.0223 0.0850" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0223 -0.0223 0.0850" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0121 -0.0291 0.0850" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0121 -0.0291 0.0850" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0315 0.0850" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0315 0.0850" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0121 -0.0291 0.0850" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0121 -0.0291 0.0850" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0223 -0.0223 0.0850" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0223 -0.0223 0.0850" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0291 -0.0121 0.0850" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0291 -0.0121 0.0850" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0030 0.0136 0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
