<?xml version="1.0"?>
<robot name="white cup">
  <link name="body">
    <inertial><origin xyz="0.0000 0.0000 0.0400"/><mass value="0.1642"/><inertia ixx="0.000285" ixy="0" ixz="0" iyy="0.000285" iyz="0" izz="0.000175"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0330" length="0.0800"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0400" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0330" length="0.0800"/></geometry></collision>
  </link>
  <link name="rim">
    <inertial><origin xyz="0.0000 0.0000 0.0850"/><mass value="0.0205"/><inertia ixx="0.000016" ixy="0" ixz="0" iyy="0.000016" iyz="0" izz="0.000000"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0330" length="0.0100"/></geometry><material name="rim_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0330" length="0.0100"/></geometry></collision>
  </link>
  <joint name="body_to_rim" type="fixed"><parent link="body"/><child link="rim"/><origin xyz="0 0 0"/></joint>
</robot>
