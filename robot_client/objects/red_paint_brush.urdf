<?xml version="1.0"?>
<robot name="red paint brush">
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.07000 0.00000 0.01100"/><mass value="0.0346"/><inertia ixx="0.0000028" ixy="0" ixz="0" iyy="0.0000579" iyz="0" izz="0.0000579"/></inertial>
    <visual><origin xyz="-0.0700 0.0000 0.0110" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0110" length="0.1400"/></geometry><material name="handle_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="-0.0700 0.0000 0.0110" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0110" length="0.1400"/></geometry></collision>
  </link>
  <link name="bristles">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.02500 0.00000 0.01100"/><mass value="0.0086"/><inertia ixx="0.0000010" ixy="0" ixz="0" iyy="0.0000019" iyz="0" izz="0.0000027"/></inertial>
    <visual><origin xyz="0.0250 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0350 0.0140"/></geometry><material name="bristles_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0250 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0500 0.0350 0.0140"/></geometry></collision>
  </link>
  <joint name="handle_to_bristles" type="fixed"><parent link="handle"/><child link="bristles"/><origin xyz="0 0 0"/></joint>
</robot>
