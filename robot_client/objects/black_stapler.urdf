<?xml version="1.0"?>
<robot name="black stapler">
  <link name="base">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.01339 0.00000 0.00957"/><mass value="0.0963"/><inertia ixx="0.0000290" ixy="0" ixz="0" iyy="0.0002530" iyz="0" izz="0.0002497"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1450 0.0400 0.0120"/></geometry><material name="base_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1450 0.0400 0.0120"/></geometry></collision>
    <visual><origin xyz="-0.0600 0.0000 0.0220" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0250 0.0400 0.0200"/></geometry><material name="base_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0600 0.0000 0.0220" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0250 0.0400 0.0200"/></geometry></collision>
  </link>
  <link name="arm">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00362 0.00000 0.04050"/><mass value="0.2023"/><inertia ixx="0.0000221" ixy="0" ixz="0" iyy="0.0003248" iyz="0" izz="0.0003372"/></inertial>
    <visual><origin xyz="0.0036 0.0000 0.0405" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1377 0.0320 0.0170"/></geometry><material name="arm_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="0.0036 0.0000 0.0405" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1377 0.0320 0.0170"/></geometry></collision>
  </link>
  <joint name="base_to_arm" type="fixed"><parent link="base"/><child link="arm"/><origin xyz="0 0 0"/></joint>
</robot>
