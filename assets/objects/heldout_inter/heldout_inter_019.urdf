<?xml version="1.0"?>
<robot name="heldout_inter_019">
  <link name="base">
    <inertial><origin xyz="-0.03950 0.00000 0.25623" rpy="0 0 0"/><mass value="7.39450"/><inertia ixx="0.337497" ixy="0" ixz="0" iyy="0.287666" iyz="0" izz="0.224871"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.37687 0.47212 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.37687 0.47212 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.56241" rpy="0 0 0"/><geometry><box size="0.37687 0.47212 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.56241" rpy="0 0 0"/><geometry><box size="0.37687 0.47212 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22856 0.28496" rpy="0 0 0"/><geometry><box size="0.37687 0.01500 0.56991"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22856 0.28496" rpy="0 0 0"/><geometry><box size="0.37687 0.01500 0.56991"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22856 0.28496" rpy="0 0 0"/><geometry><box size="0.37687 0.01500 0.56991"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22856 0.28496" rpy="0 0 0"/><geometry><box size="0.37687 0.01500 0.56991"/></geometry></collision>
    <visual><origin xyz="-0.18093 0.00000 0.28496" rpy="0 0 0"/><geometry><box size="0.01500 0.47212 0.56991"/></geometry></visual>
    <collision><origin xyz="-0.18093 0.00000 0.28496" rpy="0 0 0"/><geometry><box size="0.01500 0.47212 0.56991"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.08597" rpy="0 0 0"/><geometry><box size="0.37687 0.47212 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.08597" rpy="0 0 0"/><geometry><box size="0.37687 0.47212 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.23406 0.23447" rpy="0 0 0"/><mass value="1.63237"/><inertia ixx="0.059215" ixy="0" ixz="0" iyy="0.029437" iyz="0" izz="0.029840"/></inertial>
    <visual><origin xyz="0.00750 -0.23406 0.23447" rpy="0 0 0"/><geometry><box size="0.01500 0.46812 0.46494"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.23406 0.23447" rpy="0 0 0"/><geometry><box size="0.01500 0.46812 0.46494"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01342 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02862"/><inertia ixx="0.000040" ixy="0" ixz="0" iyy="0.000042" iyz="0" izz="0.000002"/></inertial>
    <visual><origin xyz="0.01342 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02684 0.01175 0.12967"/></geometry></visual>
    <collision><origin xyz="0.01342 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02684 0.01175 0.12967"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.18843 0.23606 0.08597" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.45312 0.23447" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
