<?xml version="1.0"?>
<robot name="white scrub brush">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.07000 0.00000 0.02600"/><mass value="0.0361"/><inertia ixx="0.0000016" ixy="0" ixz="0" iyy="0.0000594" iyz="0" izz="0.0000602"/></inertial>
    <visual><origin xyz="-0.0700 0.0000 0.0260" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1400 0.0200 0.0120"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="-0.0700 0.0000 0.0260" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1400 0.0200 0.0120"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.03250 0.00000 0.01900"/><mass value="0.0440"/><inertia ixx="0.0000081" ixy="0" ixz="0" iyy="0.0000162" iyz="0" izz="0.0000229"/></inertial>
    <visual><origin xyz="0.0325 0.0000 0.0190" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0650 0.0450 0.0140"/></geometry><material name="head_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0325 0.0000 0.0190" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0650 0.0450 0.0140"/></geometry></collision>
  </link>
  <link name="bristles">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.03250 0.00000 0.00600"/><mass value="0.0098"/><inertia ixx="0.0000014" ixy="0" ixz="0" iyy="0.0000031" iyz="0" izz="0.0000042"/></inertial>
    <visual><origin xyz="0.0325 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0600 0.0390 0.0120"/></geometry><material name="bristles_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0325 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0600 0.0390 0.0120"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
  <joint name="handle_to_bristles" type="fixed"><parent link="handle"/><child link="bristles"/><origin xyz="0 0 0"/></joint>
</robot>
