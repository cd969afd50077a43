<?xml version="1.0"?>
<robot name="white jug">
  <link name="body">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.06831"/><mass value="0.4988"/><inertia ixx="0.0019190" ixy="0" ixz="0" iyy="0.0019190" iyz="0" izz="0.0010428"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_jug__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_jug__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.07557 0.00000 0.09200"/><mass value="0.0583"/><inertia ixx="0.0000529" ixy="0" ixz="0" iyy="0.0000692" iyz="0" izz="0.0000188"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_jug__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.150 0.300 0.850 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_jug__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="spout">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.05443 -0.00000 0.15181"/><mass value="0.0409"/><inertia ixx="0.0000088" ixy="0" ixz="0" iyy="0.0000139" iyz="0" izz="0.0000112"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_jug__spout_0.obj"/></geometry><material name="spout_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_jug__spout_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_spout" type="fixed"><parent link="body"/><child link="spout"/><origin xyz="0 0 0"/></joint>
</robot>
