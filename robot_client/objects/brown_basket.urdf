<?xml version="1.0"?>
<robot name="brown basket">
  <link name="body">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.03466"/><mass value="0.2584"/><inertia ixx="0.0011528" ixy="0" ixz="0" iyy="0.0011528" iyz="0" izz="0.0015701"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="brown_basket__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="brown_basket__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.14959"/><mass value="0.0351"/><inertia ixx="0.0000434" ixy="0" ixz="0" iyy="0.0001520" iyz="0" izz="0.0001102"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="brown_basket__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="brown_basket__handle_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
</robot>
