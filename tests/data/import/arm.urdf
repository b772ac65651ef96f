<?xml version="1.0"?>
<!-- A robot arm, which is not a pile: its revolute joint and its package:// mesh are named. -->
<robot name="arm">
  <link name="world"/>
  <link name="base"><collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision></link>
  <joint name="base_fixed" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0 0 0.05"/></joint>
  <link name="shoulder">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="package://arm_description/meshes/shoulder.stl"/></geometry></collision>
  </link>
  <joint name="shoulder_pan" type="revolute"><parent link="base"/><child link="shoulder"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="tool">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="package://arm_description/meshes/tool.stl"/></geometry></collision>
  </link>
  <joint name="tool_free" type="floating"><parent link="world"/><child link="tool"/><origin xyz="1 0 0.5"/></joint>
</robot>
