<?xml version="1.0"?>
<robot name="blue pliers">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05000 0.00000 0.00800"/><mass value="0.0688"/><inertia ixx="0.0000106" ixy="0" ixz="0" iyy="0.0000588" iyz="0" izz="0.0000665"/></inertial>
    <visual><origin xyz="-0.0500 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1000 0.0400 0.0160"/></geometry><material name="handle_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="-0.0500 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1000 0.0400 0.0160"/></geometry></collision>
  </link>
  <link name="jaws">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.02500 0.00000 0.00800"/><mass value="0.1256"/><inertia ixx="0.0000069" ixy="0" ixz="0" iyy="0.0000288" iyz="0" izz="0.0000304"/></inertial>
    <visual><origin xyz="0.0250 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0200 0.0160"/></geometry><material name="jaws_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0250 0.0000 0.0080" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0200 0.0160"/></geometry></collision>
  </link>
  <joint name="handle_to_jaws" type="fixed"><parent link="handle"/><child link="jaws"/><origin xyz="0 0 0"/></joint>
</robot>
