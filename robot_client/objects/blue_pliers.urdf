<?xml version="1.0"?>
<robot name="blue pliers">
  <link name="handle">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.0500 0.0000 0.0080"/><mass value="0.0384"/><inertia ixx="0.000069" ixy="0" ixz="0" iyy="0.000109" iyz="0" izz="0.000104"/></inertial>
    <visual><origin xyz="-0.0500 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1000 0.0400 0.0160"/></geometry><material name="handle_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0500 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1000 0.0400 0.0160"/></geometry></collision>
  </link>
  <link name="jaws">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0250 0.0000 0.0080"/><mass value="0.0096"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.0250 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0200 0.0160"/></geometry><material name="jaws_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0250 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0200 0.0160"/></geometry></collision>
  </link>
  <joint name="handle_to_jaws" type="fixed"><parent link="handle"/><child link="jaws"/><origin xyz="0 0 0"/></joint>
</robot>
