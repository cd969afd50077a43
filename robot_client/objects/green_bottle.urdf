<?xml version="1.0"?>
<robot name="green bottle">
  <link name="body">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0000 0.0000 0.0750"/><mass value="0.2545"/><inertia ixx="0.001551" ixy="0" ixz="0" iyy="0.001551" iyz="0" izz="0.000954"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.1500"/></geometry><material name="body_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.1500"/></geometry></collision>
  </link>
  <link name="cap">
    <contact><lateral_friction value="1.000"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.0000 0.0000 0.1650"/><mass value="0.0145"/><inertia ixx="0.000047" ixy="0" ixz="0" iyy="0.000047" iyz="0" izz="0.000002"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1650" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0160" length="0.0300"/></geometry><material name="cap_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1650" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0160" length="0.0300"/></geometry></collision>
  </link>
  <joint name="body_to_cap" type="fixed"><parent link="body"/><child link="cap"/><origin xyz="0 0 0"/></joint>
</robot>
