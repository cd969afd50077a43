<?xml version="1.0"?>
<robot name="yellow drill">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.01000 0.00000 0.16500"/><mass value="0.1785"/><inertia ixx="0.0000907" ixy="0" ixz="0" iyy="0.0004834" iyz="0" izz="0.0004671"/></inertial>
    <visual><origin xyz="0.0100 0.0000 0.1650" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1700 0.0500 0.0600"/></geometry><material name="body_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="0.0100 0.0000 0.1650" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1700 0.0500 0.0600"/></geometry></collision>
  </link>
  <link name="handle">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.02000 0.00000 0.08500"/><mass value="0.0599"/><inertia ixx="0.0000600" ixy="0" ixz="0" iyy="0.0000571" iyz="0" izz="0.0000173"/></inertial>
    <visual><origin xyz="-0.0200 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0380 0.0450 0.1000"/></geometry><material name="handle_mat"><color rgba="0.900 0.800 0.100 1"/></material></visual>
    <collision><origin xyz="-0.0200 0.0000 0.0850" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0380 0.0450 0.1000"/></geometry></collision>
  </link>
  <link name="base">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.02000 0.00000 0.01750"/><mass value="0.2048"/><inertia ixx="0.0000930" ixy="0" ixz="0" iyy="0.0001591" iyz="0" izz="0.0002103"/></inertial>
    <visual><origin xyz="-0.0200 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0650 0.0350"/></geometry><material name="base_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0200 0.0000 0.0175" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0900 0.0650 0.0350"/></geometry></collision>
  </link>
  <link name="chuck">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.11750 0.00000 0.16500"/><mass value="0.2841"/><inertia ixx="0.0000485" ixy="0" ixz="0" iyy="0.0000722" iyz="0" izz="0.0000722"/></inertial>
    <visual><origin xyz="0.1175 0.0000 0.1650" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0160" length="0.0450"/></geometry><material name="chuck_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.1175 0.0000 0.1650" rpy="0.0000 1.5708 0.0000"/><geometry><cylinder radius="0.0160" length="0.0450"/></geometry></collision>
  </link>
  <link name="trigger">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00500 0.00000 0.12250"/><mass value="0.0050"/><inertia ixx="0.0000003" ixy="0" ixz="0" iyy="0.0000003" iyz="0" izz="0.0000001"/></inertial>
    <visual><origin xyz="0.0050 0.0000 0.1225" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0140 0.0250"/></geometry><material name="trigger_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0050 0.0000 0.1225" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0120 0.0140 0.0250"/></geometry></collision>
  </link>
  <joint name="body_to_handle" type="fixed"><parent link="body"/><child link="handle"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_base" type="fixed"><parent link="body"/><child link="base"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_chuck" type="fixed"><parent link="body"/><child link="chuck"/><origin xyz="0 0 0"/></joint>
  <joint name="body_to_trigger" type="fixed"><parent link="body"/><child link="trigger"/><origin xyz="0 0 0"/></joint>
</robot>
