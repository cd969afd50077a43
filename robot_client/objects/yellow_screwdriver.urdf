<?xml version="1.0"?>
<robot name="yellow screwdriver">
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05000 0.00000 0.01500"/><mass value="0.0760"/><inertia ixx="0.0000114" ixy="0" ixz="0" iyy="0.0000690" iyz="0" izz="0.0000690"/></inertial>
    <visual><origin xyz="-0.0500 0.0000 0.0150" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0150" length="0.1000"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="-0.0500 0.0000 0.0150" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0150" length="0.1000"/></geometry></collision>
  </link>
  <link name="shaft">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.05000 0.00000 0.01500"/><mass value="0.0888"/><inertia ixx="0.0000021" ixy="0" ixz="0" iyy="0.0000750" iyz="0" izz="0.0000750"/></inertial>
    <visual><origin xyz="0.0500 0.0000 0.0150" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0060" length="0.1000"/></geometry><material name="shaft_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0500 0.0000 0.0150" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0060" length="0.1000"/></geometry></collision>
  </link>
  <joint name="handle_to_shaft" type="fixed"><parent link="handle"/><child link="shaft"/><origin xyz="0 0 0"/></joint>
</robot>
