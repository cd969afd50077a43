<?xml version="1.0"?>
<robot name="white measuring cup">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.03280"/><mass value="0.0940"/><inertia ixx="0.0001482" ixy="0" ixz="0" iyy="0.0001482" iyz="0" izz="0.0001567"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_measuring_cup__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_measuring_cup__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.09100 0.00000 0.07400"/><mass value="0.0170"/><inertia ixx="0.0000008" ixy="0" ixz="0" iyy="0.0000116" iyz="0" izz="0.0000122"/></inertial>
    <visual><origin xyz="0.0910 0.0000 0.0740" rpy="0.0000 -0.0000 0.0000"/><geometry><box size="0.0900 0.0220 0.0080"/></geometry><material name="handle_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0910 0.0000 0.0740" rpy="0.0000 -0.0000 0.0000"/><geometry><box size="0.0900 0.0220 0.0080"/></geometry></collision>
  </link>
  <link name="spout">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05492 -0.00000 0.07157"/><mass value="0.0070"/><inertia ixx="0.0000008" ixy="0" ixz="0" iyy="0.0000010" iyz="0" izz="0.0000008"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_measuring_cup__spout_0.obj"/></geometry><material name="spout_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_measuring_cup__spout_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_spout" type="fixed"><parent link="body"/><child link="spout"/><origin xyz="0 0 0"/></joint>
</robot>
