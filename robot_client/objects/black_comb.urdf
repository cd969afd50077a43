<?xml version="1.0"?>
<robot name="black comb">
  <link name="spine">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 0.00000 0.00250"/><mass value="0.0100"/><inertia ixx="0.0000001" ixy="0" ixz="0" iyy="0.0000200" iyz="0" izz="0.0000201"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1550 0.0120 0.0050"/></geometry><material name="spine_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0025" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.1550 0.0120 0.0050"/></geometry></collision>
  </link>
  <link name="teeth">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="-0.00000 0.01850 0.00200"/><mass value="0.0050"/><inertia ixx="0.0000003" ixy="0" ixz="0" iyy="0.0000092" iyz="0" izz="0.0000095"/></inertial>
    <visual><origin xyz="-0.0735 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0735 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0674 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0674 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0612 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0612 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0551 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0551 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0490 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0490 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0429 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0429 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0367 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0367 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0306 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0306 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0245 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0245 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0184 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0184 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0123 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0123 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="-0.0061 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="-0.0061 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0000 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0061 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0061 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0122 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0122 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0184 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0184 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0245 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0245 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0306 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0306 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0367 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0367 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0429 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0429 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0490 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0490 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0551 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0551 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0612 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0612 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0674 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0674 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
    <visual><origin xyz="0.0735 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry><material name="teeth_mat"><color rgba="0.120 0.120 0.120 1"/></material></visual>
    <collision><origin xyz="0.0735 0.0185 0.0020" rpy="0.0000 0.0000 0.0000"/><geometry><box size="0.0018 0.0250 0.0040"/></geometry></collision>
  </link>
  <joint name="spine_to_teeth" type="fixed"><parent link="spine"/><child link="teeth"/><origin xyz="0 0 0"/></joint>
</robot>
