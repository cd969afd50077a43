<?xml version="1.0"?>
<robot name="white bowl">
  <link name="body">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.02512"/><mass value="0.2190"/><inertia ixx="0.0005124" ixy="0" ixz="0" iyy="0.0005124" iyz="0" izz="0.0009345"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_bowl__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_bowl__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="rim">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.00000 0.05500"/><mass value="0.0455"/><inertia ixx="0.0000977" ixy="0" ixz="0" iyy="0.0000977" iyz="0" izz="0.0001946"/></inertial>
    <visual><origin xyz="0.0780 0.0000 0.0550" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0780 0.0000 0.0550" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0753 0.0202 0.0550" rpy="0.0000 0.0000 0.2618"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0753 0.0202 0.0550" rpy="0.0000 0.0000 0.2618"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0675 0.0390 0.0550" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0675 0.0390 0.0550" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0552 0.0552 0.0550" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0552 0.0552 0.0550" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0390 0.0675 0.0550" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0390 0.0675 0.0550" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0202 0.0753 0.0550" rpy="0.0000 0.0000 1.3090"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0202 0.0753 0.0550" rpy="0.0000 0.0000 1.3090"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0780 0.0550" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0780 0.0550" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0202 0.0753 0.0550" rpy="0.0000 0.0000 1.8326"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0202 0.0753 0.0550" rpy="0.0000 0.0000 1.8326"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0390 0.0675 0.0550" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0390 0.0675 0.0550" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0552 0.0552 0.0550" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0552 0.0552 0.0550" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0675 0.0390 0.0550" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0675 0.0390 0.0550" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0753 0.0202 0.0550" rpy="0.0000 0.0000 2.8798"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0753 0.0202 0.0550" rpy="0.0000 0.0000 2.8798"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0780 0.0000 0.0550" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0780 0.0000 0.0550" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0753 -0.0202 0.0550" rpy="0.0000 0.0000 3.4034"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0753 -0.0202 0.0550" rpy="0.0000 0.0000 3.4034"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0675 -0.0390 0.0550" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0675 -0.0390 0.0550" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0552 -0.0552 0.0550" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0552 -0.0552 0.0550" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0390 -0.0675 0.0550" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0390 -0.0675 0.0550" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0202 -0.0753 0.0550" rpy="0.0000 0.0000 4.4506"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0202 -0.0753 0.0550" rpy="0.0000 0.0000 4.4506"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0780 0.0550" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0780 0.0550" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0202 -0.0753 0.0550" rpy="0.0000 0.0000 4.9742"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0202 -0.0753 0.0550" rpy="0.0000 0.0000 4.9742"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0390 -0.0675 0.0550" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0390 -0.0675 0.0550" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0552 -0.0552 0.0550" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0552 -0.0552 0.0550" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0675 -0.0390 0.0550" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0675 -0.0390 0.0550" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
    <visual><origin xyz="0.0753 -0.0202 0.0550" rpy="0.0000 0.0000 6.0214"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0753 -0.0202 0.0550" rpy="0.0000 0.0000 6.0214"/><geometry><box size="0.0040 0.0216 0.0100"/></geometry></collision>
  </link>
  <link name="base">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.00425"/><mass value="0.0272"/><inertia ixx="0.0000125" ixy="0" ixz="0" iyy="0.0000125" iyz="0" izz="0.0000247"/></inertial>
    <visual><origin xyz="0.0338 0.0000 0.0043" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0338 0.0000 0.0043" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0312 0.0129 0.0043" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0312 0.0129 0.0043" rpy="0.0000 0.0000 0.3927"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0239 0.0239 0.0043" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0239 0.0239 0.0043" rpy="0.0000 0.0000 0.7854"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0129 0.0312 0.0043" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0129 0.0312 0.0043" rpy="0.0000 0.0000 1.1781"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0338 0.0043" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0338 0.0043" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0129 0.0312 0.0043" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0129 0.0312 0.0043" rpy="0.0000 0.0000 1.9635"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0239 0.0239 0.0043" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0239 0.0239 0.0043" rpy="0.0000 0.0000 2.3562"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0312 0.0129 0.0043" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0312 0.0129 0.0043" rpy="0.0000 0.0000 2.7489"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0338 0.0000 0.0043" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0338 0.0000 0.0043" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0312 -0.0129 0.0043" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0312 -0.0129 0.0043" rpy="0.0000 0.0000 3.5343"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0239 -0.0239 0.0043" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0239 -0.0239 0.0043" rpy="0.0000 0.0000 3.9270"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0129 -0.0312 0.0043" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0129 -0.0312 0.0043" rpy="0.0000 0.0000 4.3197"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0338 0.0043" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0338 0.0043" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0129 -0.0312 0.0043" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0129 -0.0312 0.0043" rpy="0.0000 0.0000 5.1051"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0239 -0.0239 0.0043" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0239 -0.0239 0.0043" rpy="0.0000 0.0000 5.4978"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
    <visual><origin xyz="0.0312 -0.0129 0.0043" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry><material name="base_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0312 -0.0129 0.0043" rpy="0.0000 0.0000 5.8905"/><geometry><box size="0.0060 0.0151 0.0085"/></geometry></collision>
  </link>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_base" type="fixed"><parent link="body"/><child link="base"/><origin xyz="0 0 0"/></joint>
</robot>
