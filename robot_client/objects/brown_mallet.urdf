<?xml version="1.0"?>
<robot name="brown mallet">
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.13950 0.00000 0.03100"/><mass value="0.0662"/><inertia ixx="0.0000064" ixy="0" ixz="0" iyy="0.0002823" iyz="0" izz="0.0002823"/></inertial>
    <visual><origin xyz="-0.1395 0.0000 0.0310" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.2250"/></geometry><material name="handle_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="-0.1395 0.0000 0.0310" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0120" length="0.2250"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.900"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.03100"/><mass value="0.3804"/><inertia ixx="0.0004714" ixy="0" ixz="0" iyy="0.0002437" iyz="0" izz="0.0004714"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0310" rpy="1.5708 0.0000 0.0000"/><geometry><cylinder radius="0.0310" length="0.1050"/></geometry><material name="head_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0310" rpy="1.5708 0.0000 0.0000"/><geometry><cylinder radius="0.0310" length="0.1050"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
