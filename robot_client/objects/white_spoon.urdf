<?xml version="1.0"?>
<robot name="white spoon">
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.06500 0.00000 0.00800"/><mass value="0.0216"/><inertia ixx="0.0000009" ixy="0" ixz="0" iyy="0.0000309" iyz="0" izz="0.0000309"/></inertial>
    <visual><origin xyz="-0.0650 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0160 0.0160"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0650 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1300 0.0160 0.0160"/></geometry></collision>
  </link>
  <link name="bowl">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.02750 0.00000 0.01000"/><mass value="0.0286"/><inertia ixx="0.0000048" ixy="0" ixz="0" iyy="0.0000082" iyz="0" izz="0.0000110"/></inertial>
    <visual><origin xyz="0.0275 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0550 0.0400 0.0200"/></geometry><material name="bowl_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0275 0.0000 0.0100" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0550 0.0400 0.0200"/></geometry></collision>
  </link>
  <joint name="handle_to_bowl" type="fixed"><parent link="handle"/><child link="bowl"/><origin xyz="0 0 0"/></joint>
</robot>
