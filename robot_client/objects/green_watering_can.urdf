<?xml version="1.0"?>
<robot name="green watering can">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.06709"/><mass value="0.2545"/><inertia ixx="0.0011187" ixy="0" ixz="0" iyy="0.0011187" iyz="0" izz="0.0007730"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 -0.00000 0.18659"/><mass value="0.0362"/><inertia ixx="0.0000128" ixy="0" ixz="0" iyy="0.0000409" iyz="0" izz="0.0000300"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__handle_0.obj"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__handle_0_collision.obj"/></geometry></collision>
  </link>
  <link name="spout">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.11324 -0.00000 0.09408"/><mass value="0.0592"/><inertia ixx="0.0001452" ixy="0" ixz="0" iyy="0.0002462" iyz="0" izz="0.0001067"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__spout_0.obj"/></geometry><material name="spout_mat"><color rgba="0.150 0.650 0.250 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__spout_0_collision.obj"/></geometry></collision>
  </link>
  <link name="nozzle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.18940 -0.00000 0.18548"/><mass value="0.0235"/><inertia ixx="0.0000073" ixy="0" ixz="0" iyy="0.0000075" iyz="0" izz="0.0000078"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__nozzle_0.obj"/></geometry><material name="nozzle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="green_watering_can__nozzle_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_spout" type="fixed"><parent link="body"/><child link="spout"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_nozzle" type="fixed"><parent link="body"/><child link="nozzle"/><origin xyz="0 0 0"/></joint>
</robot>
