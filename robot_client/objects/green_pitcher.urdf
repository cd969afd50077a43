<?xml version="1.0"?>
<robot name="green pitcher">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.08840"/><mass value="0.2175"/><inertia ixx="0.0010004" ixy="0" ixz="0" iyy="0.0010004" iyz="0" izz="0.0003531"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_pitcher__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_pitcher__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.07081 0.00000 0.12675"/><mass value="0.0221"/><inertia ixx="0.0000230" ixy="0" ixz="0" iyy="0.0000287" iyz="0" izz="0.0000064"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_pitcher__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_pitcher__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="spout">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05726 -0.00000 0.18799"/><mass value="0.0149"/><inertia ixx="0.0000025" ixy="0" ixz="0" iyy="0.0000038" iyz="0" izz="0.0000033"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_pitcher__spout_0.obj"/></geometry><material name="spout_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_pitcher__spout_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_spout" type="fixed"><parent link="body"/><child link="spout"/><origin xyz="0 0 0"/></joint>
</robot>
