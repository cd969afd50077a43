<?xml version="1.0"?>
<robot name="red paint brush">
  <link name="handle">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.0700 0.0000 0.0110"/><mass value="0.0319"/><inertia ixx="0.000113" ixy="0" ixz="0" iyy="0.000178" iyz="0" izz="0.000170"/></inertial>
    <visual><origin xyz="-0.0700 0.0000 0.0110" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0110" length="0.1400"/></geometry><material name="handle_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0700 0.0000 0.0110" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0110" length="0.1400"/></geometry></collision>
  </link>
  <link name="bristles">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0250 0.0000 0.0110"/><mass value="0.0147"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000011" iyz="0" izz="0.000010"/></inertial>
    <visual><origin xyz="0.0250 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0350 0.0140"/></geometry><material name="bristles_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0250 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0350 0.0140"/></geometry></collision>
  </link>
  <joint name="handle_to_bristles" type="fixed"><parent link="handle"/><child link="bristles"/><origin xyz="0 0 0"/></joint>
</robot>
