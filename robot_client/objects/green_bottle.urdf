<?xml version="1.0"?>
<robot name="green bottle">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.07500"/><mass value="0.4241"/><inertia ixx="0.0009225" ixy="0" ixz="0" iyy="0.0009225" iyz="0" izz="0.0002545"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.1500"/></geometry><material name="body_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0300" length="0.1500"/></geometry></collision>
  </link>
  <link name="cap">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.16500"/><mass value="0.0259"/><inertia ixx="0.0000042" ixy="0" ixz="0" iyy="0.0000042" iyz="0" izz="0.0000044"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1650" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0160" length="0.0300"/></geometry><material name="cap_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1650" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0160" length="0.0300"/></geometry></collision>
  </link>
  <joint name="body_to_cap" type="fixed"><parent link="body"/><child link="cap"/><origin xyz="0 0 0"/></joint>
</robot>
