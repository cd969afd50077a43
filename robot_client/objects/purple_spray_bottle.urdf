<?xml version="1.0"?>
<robot name="purple spray bottle">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.07500"/><mass value="0.4050"/><inertia ixx="0.0008277" ixy="0" ixz="0" iyy="0.0008809" iyz="0" izz="0.0001898"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0600 0.0450 0.1500"/></geometry><material name="body_mat"><color rgba="0.550 0.200 0.700 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0750" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0600 0.0450 0.1500"/></geometry></collision>
  </link>
  <link name="trigger">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.17500"/><mass value="0.0376"/><inertia ixx="0.0000091" ixy="0" ixz="0" iyy="0.0000117" iyz="0" izz="0.0000051"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1750" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0350 0.0200 0.0500"/></geometry><material name="trigger_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1750" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0350 0.0200 0.0500"/></geometry></collision>
  </link>
  <joint name="body_to_trigger" type="fixed"><parent link="body"/><child link="trigger"/><origin xyz="0 0 0"/></joint>
</robot>
