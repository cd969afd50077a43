<?xml version="1.0"?>
<robot name="silver kettle">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.05225"/><mass value="0.4299"/><inertia ixx="0.0019988" ixy="0" ixz="0" iyy="0.0019988" iyz="0" izz="0.0017908"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_kettle__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_kettle__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.17982"/><mass value="0.0519"/><inertia ixx="0.0000667" ixy="0" ixz="0" iyy="0.0000272" iyz="0" izz="0.0000427"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_kettle__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_kettle__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="spout">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.09081 -0.00000 0.07006"/><mass value="0.0680"/><inertia ixx="0.0000350" ixy="0" ixz="0" iyy="0.0000610" iyz="0" izz="0.0000350"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_kettle__spout_0.obj"/></geometry><material name="spout_mat"><color rgba="0.750 0.750 0.780 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="silver_kettle__spout_0_collision.obj"/></geometry></collision>
  </link>
  <link name="lid">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.14300"/><mass value="0.0664"/><inertia ixx="0.0000728" ixy="0" ixz="0" iyy="0.0000728" iyz="0" izz="0.0001451"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1430" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0573" length="0.0060"/></geometry><material name="lid_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1430" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0573" length="0.0060"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_spout" type="fixed"><parent link="body"/><child link="spout"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_lid" type="fixed"><parent link="body"/><child link="lid"/><origin xyz="0 0 0"/></joint>
</robot>
