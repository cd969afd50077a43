<?xml version="1.0"?>
<robot name="brown axe">
  <link name="handle">
    <contact><lateral_friction value="0.650"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.16000 0.00000 0.01400"/><mass value="0.1747"/><inertia ixx="0.0000245" ixy="0" ixz="0" iyy="0.0015024" iyz="0" izz="0.0015040"/></inertial>
    <visual><origin xyz="-0.1600 0.0000 0.0140" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.3200 0.0300 0.0280"/></geometry><material name="handle_mat"><color rgba="0.500 0.320 0.150 1"/></material></visual>
    <collision><origin xyz="-0.1600 0.0000 0.0140" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.3200 0.0300 0.0280"/></geometry></collision>
  </link>
  <link name="head">
    <contact><lateral_friction value="0.500"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.02200 0.02340 0.01400"/><mass value="0.9185"/><inertia ixx="0.0013241" ixy="0" ixz="0" iyy="0.0001856" iyz="0" izz="0.0014485"/></inertial>
    <visual><origin xyz="0.0220 0.0234 0.0140" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0450 0.1300 0.0200"/></geometry><material name="head_mat"><color rgba="0.500 0.500 0.520 1"/></material></visual>
    <collision><origin xyz="0.0220 0.0234 0.0140" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0450 0.1300 0.0200"/></geometry></collision>
  </link>
  <joint name="handle_to_head" type="fixed"><parent link="handle"/><child link="head"/><origin xyz="0 0 0"/></joint>
</robot>
