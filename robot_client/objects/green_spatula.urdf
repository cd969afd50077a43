<?xml version="1.0"?>
<robot name="green spatula">
  <link name="handle">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.0800 0.0000 0.0110"/><mass value="0.0465"/><inertia ixx="0.000212" ixy="0" ixz="0" iyy="0.000336" iyz="0" izz="0.000322"/></inertial>
    <visual><origin xyz="-0.0800 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1600 0.0220 0.0220"/></geometry><material name="handle_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="-0.0800 0.0000 0.0110" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1600 0.0220 0.0220"/></geometry></collision>
  </link>
  <link name="flipper">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0450 0.0000 0.0060"/><mass value="0.0454"/><inertia ixx="0.000065" ixy="0" ixz="0" iyy="0.000104" iyz="0" izz="0.000100"/></inertial>
    <visual><origin xyz="0.0450 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0700 0.0120"/></geometry><material name="flipper_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0450 0.0000 0.0060" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0700 0.0120"/></geometry></collision>
  </link>
  <joint name="handle_to_flipper" type="fixed"><parent link="handle"/><child link="flipper"/><origin xyz="0 0 0"/></joint>
</robot>
