<?xml version="1.0"?>
<robot name="white milk jug">
  <link name="body">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.07694"/><mass value="0.6164"/><inertia ixx="0.0020761" ixy="0" ixz="0" iyy="0.0020761" iyz="0" izz="0.0005933"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_milk_jug__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_milk_jug__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.04916 0.00000 0.12070"/><mass value="0.0286"/><inertia ixx="0.0000194" ixy="0" ixz="0" iyy="0.0000240" iyz="0" izz="0.0000062"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_milk_jug__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_milk_jug__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="neck">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.17750"/><mass value="0.0128"/><inertia ixx="0.0000013" ixy="0" ixz="0" iyy="0.0000013" iyz="0" izz="0.0000022"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_milk_jug__neck_0.obj"/></geometry><material name="neck_mat"><color rgba="0.920 0.920 0.900 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="white_milk_jug__neck_0_collision.obj"/></geometry></collision>
  </link>
  <link name="cap">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.19300"/><mass value="0.0165"/><inertia ixx="0.0000020" ixy="0" ixz="0" iyy="0.0000020" iyz="0" izz="0.0000034"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.1930" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0175" length="0.0160"/></geometry><material name="cap_mat"><color rgba="0.800 0.150 0.150 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.1930" rpy="0.0000 0.0000 0.0000"/><geometry><cylinder radius="0.0175" length="0.0160"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_neck" type="fixed"><parent link="body"/><child link="neck"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_cap" type="fixed"><parent link="body"/><child link="cap"/><origin xyz="0 0 0"/></joint>
</robot>
