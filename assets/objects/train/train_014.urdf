<?xml version="1.0"?>
<robot name="train_014">
  <link name="base">
    <inertial><origin xyz="-0.04598 0.00000 0.30844" rpy="0 0 0"/><mass value="9.56312"/><inertia ixx="0.629784" ixy="0" ixz="0" iyy="0.492370" iyz="0" izz="0.382019"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39175 0.57087 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39175 0.57087 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.67395" rpy="0 0 0"/><geometry><box size="0.39175 0.57087 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.67395" rpy="0 0 0"/><geometry><box size="0.39175 0.57087 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.27794 0.34072" rpy="0 0 0"/><geometry><box size="0.39175 0.01500 0.68145"/></geometry></visual>
    <collision><origin xyz="0.00000 0.27794 0.34072" rpy="0 0 0"/><geometry><box size="0.39175 0.01500 0.68145"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.27794 0.34072" rpy="0 0 0"/><geometry><box size="0.39175 0.01500 0.68145"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.27794 0.34072" rpy="0 0 0"/><geometry><box size="0.39175 0.01500 0.68145"/></geometry></collision>
    <visual><origin xyz="-0.18837 0.00000 0.34072" rpy="0 0 0"/><geometry><box size="0.01500 0.57087 0.68145"/></geometry></visual>
    <collision><origin xyz="-0.18837 0.00000 0.34072" rpy="0 0 0"/><geometry><box size="0.01500 0.57087 0.68145"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11066" rpy="0 0 0"/><geometry><box size="0.39175 0.57087 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11066" rpy="0 0 0"/><geometry><box size="0.39175 0.57087 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.28344 0.27789" rpy="0 0 0"/><mass value="2.34594"/><inertia ixx="0.122343" ixy="0" ixz="0" iyy="0.059566" iyz="0" izz="0.062866"/></inertial>
    <visual><origin xyz="0.00750 -0.28344 0.27789" rpy="0 0 0"/><geometry><box size="0.01500 0.56687 0.55178"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.28344 0.27789" rpy="0 0 0"/><geometry><box size="0.01500 0.56687 0.55178"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03698 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02904"/><inertia ixx="0.000025" ixy="0" ixz="0" iyy="0.000031" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.04574 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01675 0.01675 0.09996"/></geometry></visual>
    <collision><origin xyz="0.04574 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01675 0.01675 0.09996"/></geometry></collision>
    <visual><origin xyz="0.01868 0.00000 0.03323" rpy="0 0 0"/><geometry><box size="0.03736 0.01340 0.01340"/></geometry></visual>
    <collision><origin xyz="0.01868 0.00000 0.03323" rpy="0 0 0"/><geometry><box size="0.03736 0.01340 0.01340"/></geometry></collision>
    <visual><origin xyz="0.01868 0.00000 -0.03323" rpy="0 0 0"/><geometry><box size="0.03736 0.01340 0.01340"/></geometry></visual>
    <collision><origin xyz="0.01868 0.00000 -0.03323" rpy="0 0 0"/><geometry><box size="0.03736 0.01340 0.01340"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.19587 0.28544 0.11066" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.50016 0.25012" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
