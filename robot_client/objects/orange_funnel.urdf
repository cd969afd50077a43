<?xml version="1.0"?>
<robot name="orange funnel">
  <link name="body">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.07999"/><mass value="0.0559"/><inertia ixx="0.0000838" ixy="0" ixz="0" iyy="0.0000838" iyz="0" izz="0.0001341"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="orange_funnel__body_0.obj"/></geometry><material name="body_mat"><color rgba="0.950 0.500 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="orange_funnel__body_0_collision.obj"/></geometry></collision>
  </link>
  <link name="stem">
    <contact><lateral_friction value="0.550"/><spinning_friction value="0.001"/><rolling_friction value="0.0001"/></contact>
    <inertial><origin xyz="0.00000 -0.00000 0.02758"/><mass value="0.0182"/><inertia ixx="0.0000054" ixy="0" ixz="0" iyy="0.0000053" iyz="0" izz="0.0000015"/></inertial>
    <visual><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="orange_funnel__stem_0.obj"/></geometry><material name="stem_mat"><color rgba="0.950 0.500 0.100 1"/></material></visual>
    <collision><origin xyz="0.0000 0.0000 0.0000" rpy="0.0000 0.0000 0.0000"/><geometry><mesh filename="orange_funnel__stem_0_collision.obj"/></geometry></collision>
  </link>
  <joint name="body_to_stem" type="fixed"><parent link="body"/><child link="stem"/><origin xyz="0 0 0"/></joint>
</robot>
