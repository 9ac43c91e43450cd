<?xml version="1.0"?>
<robot name="heldout_inter_007">
  <link name="base">
    <inertial><origin xyz="-0.03845 0.00000 0.27678" rpy="0 0 0"/><mass value="6.93035"/><inertia ixx="0.315846" ixy="0" ixz="0" iyy="0.294876" iyz="0" izz="0.175576"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36586 0.41251 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36586 0.41251 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.60628" rpy="0 0 0"/><geometry><box size="0.36586 0.41251 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.60628" rpy="0 0 0"/><geometry><box size="0.36586 0.41251 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.19875 0.30689" rpy="0 0 0"/><geometry><box size="0.36586 0.01500 0.61378"/></geometry></visual>
    <collision><origin xyz="0.00000 0.19875 0.30689" rpy="0 0 0"/><geometry><box size="0.36586 0.01500 0.61378"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.19875 0.30689" rpy="0 0 0"/><geometry><box size="0.36586 0.01500 0.61378"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.19875 0.30689" rpy="0 0 0"/><geometry><box size="0.36586 0.01500 0.61378"/></geometry></collision>
    <visual><origin xyz="-0.17543 0.00000 0.30689" rpy="0 0 0"/><geometry><box size="0.01500 0.41251 0.61378"/></geometry></visual>
    <collision><origin xyz="-0.17543 0.00000 0.30689" rpy="0 0 0"/><geometry><box size="0.01500 0.41251 0.61378"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07640" rpy="0 0 0"/><geometry><box size="0.36586 0.41251 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07640" rpy="0 0 0"/><geometry><box size="0.36586 0.41251 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.20425 0.26119" rpy="0 0 0"/><mass value="1.58823"/><inertia ixx="0.057653" ixy="0" ixz="0" iyy="0.035596" iyz="0" izz="0.022117"/></inertial>
    <visual><origin xyz="0.00750 0.20425 0.26119" rpy="0 0 0"/><geometry><box size="0.01500 0.40851 0.51839"/></geometry></visual>
    <collision><origin xyz="0.00750 0.20425 0.26119" rpy="0 0 0"/><geometry><box size="0.01500 0.40851 0.51839"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01555 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04413"/><inertia ixx="0.000110" ixy="0" ixz="0" iyy="0.000113" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01555 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03111 0.01175 0.17255"/></geometry></visual>
    <collision><origin xyz="0.01555 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03111 0.01175 0.17255"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.18293 -0.20625 0.07640" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.39351 0.26119" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
