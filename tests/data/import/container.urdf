<?xml version="1.0"?>
<!-- A container for sda scene import's tests: a floor and a back wall fixed to the world, two
     cartons on floating joints, and a can whose mesh is named relative to this file. -->
<robot name="container">
  <link name="world"/>
  <link name="floor">
    <collision><origin xyz="0.4 0 -0.05"/><geometry><box size="1.4 1.2 0.1"/></geometry></collision>
  </link>
  <joint name="floor_fixed" type="fixed"><parent link="world"/><child link="floor"/><origin xyz="0.1 0 0"/></joint>
  <link name="back_wall">
    <collision><geometry><box size="0.1 1.2 1.0"/></geometry></collision>
  </link>
  <!-- Fixed to the floor link (0.1 m along x), not to the world: at 0.1 + 1.1 = 1.2. -->
  <joint name="wall_fixed" type="fixed"><parent link="floor"/><child link="back_wall"/><origin xyz="1.1 0 0.5"/></joint>
  <link name="carton_a">
    <inertial><mass value="4"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.4 0.3 0.3"/></geometry></collision>
  </link>
  <joint name="carton_a_free" type="floating"><parent link="world"/><child link="carton_a"/><origin xyz="0.9 -0.2 0.15" rpy="0 0 0.5"/></joint>
  <link name="carton_b">
    <inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.3 0.3 0.2"/></geometry></collision>
  </link>
  <joint name="carton_b_free" type="floating"><parent link="world"/><child link="carton_b"/><origin xyz="0.9 0.25 0.1"/></joint>
  <link name="block">
    <inertial><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="meshes/corner_cube.obj"/></geometry></collision>
  </link>
  <joint name="block_free" type="floating"><parent link="world"/><child link="block"/><origin xyz="0.3 0 0"/></joint>
</robot>
