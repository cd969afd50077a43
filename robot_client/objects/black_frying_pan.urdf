<?xml version="1.0"?>
<robot name="black frying pan">
  <link name="bowl">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.00930"/><mass value="0.7468"/><inertia ixx="0.0020977" ixy="0" ixz="0" iyy="0.0020977" iyz="0" izz="0.0038665"/></inertial>
    <visual><origin xyz="0.0850 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0850 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="0.0736 0.0425 0.0175" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0736 0.0425 0.0175" rpy="0.0000 0.0000 0.5236"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="0.0425 0.0736 0.0175" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0425 0.0736 0.0175" rpy="0.0000 0.0000 1.0472"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0850 0.0175" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0850 0.0175" rpy="0.0000 0.0000 1.5708"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="-0.0425 0.0736 0.0175" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0425 0.0736 0.0175" rpy="0.0000 0.0000 2.0944"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="-0.0736 0.0425 0.0175" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0736 0.0425 0.0175" rpy="0.0000 0.0000 2.6180"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="-0.0850 0.0000 0.0175" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0850 0.0000 0.0175" rpy="0.0000 0.0000 3.1416"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="-0.0736 -0.0425 0.0175" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0736 -0.0425 0.0175" rpy="0.0000 0.0000 3.6652"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="-0.0425 -0.0736 0.0175" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0425 -0.0736 0.0175" rpy="0.0000 0.0000 4.1888"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="-0.0000 -0.0850 0.0175" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0000 -0.0850 0.0175" rpy="0.0000 0.0000 4.7124"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="0.0425 -0.0736 0.0175" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0425 -0.0736 0.0175" rpy="0.0000 0.0000 5.2360"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="0.0736 -0.0425 0.0175" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0736 -0.0425 0.0175" rpy="0.0000 0.0000 5.7596"/><geometry><box size="0.0060 0.0477 0.0350"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1615 0.1615 0.0060"/></geometry><material name="bowl_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0030" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1615 0.1615 0.0060"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.16000 0.00000 0.02000"/><mass value="0.0922"/><inertia ixx="0.0000089" ixy="0" ixz="0" iyy="0.0001767" iyz="0" izz="0.0001781"/></inertial>
    <visual><origin xyz="0.1600 0.0000 0.0200" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1500 0.0260 0.0220"/></geometry><material name="handle_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.1600 0.0000 0.0200" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1500 0.0260 0.0220"/></geometry></collision>
  </link>
  <joint name="bowl_to_handle" type="fixed"><parent link="bowl"/><child link="handle"/><origin xyz="0 0 0"/></joint>
</robot>
