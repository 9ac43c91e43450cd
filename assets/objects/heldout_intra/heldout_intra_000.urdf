<?xml version="1.0"?>
<robot name="heldout_intra_000">
  <link name="base">
    <inertial><origin xyz="-0.02852 0.00000 0.15514" rpy="0 0 0"/><mass value="5.00439"/><inertia ixx="0.119797" ixy="0" ixz="0" iyy="0.096955" iyz="0" izz="0.131484"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36091 0.43015 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36091 0.43015 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.31224" rpy="0 0 0"/><geometry><box size="0.36091 0.43015 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.31224" rpy="0 0 0"/><geometry><box size="0.36091 0.43015 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.20758 0.15987" rpy="0 0 0"/><geometry><box size="0.36091 0.01500 0.31974"/></geometry></visual>
    <collision><origin xyz="0.00000 0.20758 0.15987" rpy="0 0 0"/><geometry><box size="0.36091 0.01500 0.31974"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.20758 0.15987" rpy="0 0 0"/><geometry><box size="0.36091 0.01500 0.31974"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.20758 0.15987" rpy="0 0 0"/><geometry><box size="0.36091 0.01500 0.31974"/></geometry></collision>
    <visual><origin xyz="-0.17296 0.00000 0.15987" rpy="0 0 0"/><geometry><box size="0.01500 0.43015 0.31974"/></geometry></visual>
    <collision><origin xyz="-0.17296 0.00000 0.15987" rpy="0 0 0"/><geometry><box size="0.01500 0.43015 0.31974"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.13448" rpy="0 0 0"/><geometry><box size="0.36091 0.43015 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.13448" rpy="0 0 0"/><geometry><box size="0.36091 0.43015 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.16932 0.00000 -0.02319" rpy="0 0 0"/><mass value="2.43529"/><inertia ixx="0.036492" ixy="0" ixz="0" iyy="0.027542" iyz="0" izz="0.054748"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39615 0.15126"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39615 0.15126"/></geometry></collision>
    <visual><origin xyz="-0.17546 0.00000 -0.06013" rpy="0 0 0"/><geometry><box size="0.32091 0.39015 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17546 0.00000 -0.06013" rpy="0 0 0"/><geometry><box size="0.32091 0.39015 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17546 0.18758 0.00000" rpy="0 0 0"/><geometry><box size="0.32091 0.01500 0.13526"/></geometry></visual>
    <collision><origin xyz="-0.17546 0.18758 0.00000" rpy="0 0 0"/><geometry><box size="0.32091 0.01500 0.13526"/></geometry></collision>
    <visual><origin xyz="-0.17546 -0.18758 0.00000" rpy="0 0 0"/><geometry><box size="0.32091 0.01500 0.13526"/></geometry></visual>
    <collision><origin xyz="-0.17546 -0.18758 0.00000" rpy="0 0 0"/><geometry><box size="0.32091 0.01500 0.13526"/></geometry></collision>
    <visual><origin xyz="-0.32841 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39015 0.13526"/></geometry></visual>
    <collision><origin xyz="-0.32841 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39015 0.13526"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04323 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02726"/><inertia ixx="0.000045" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000052"/></inertial>
    <visual><origin xyz="0.05177 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01406 0.13977 0.01406"/></geometry></visual>
    <collision><origin xyz="0.05177 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01406 0.13977 0.01406"/></geometry></collision>
    <visual><origin xyz="0.02237 0.05583 0.00000" rpy="0 0 0"/><geometry><box size="0.04474 0.01125 0.01125"/></geometry></visual>
    <collision><origin xyz="0.02237 0.05583 0.00000" rpy="0 0 0"/><geometry><box size="0.04474 0.01125 0.01125"/></geometry></collision>
    <visual><origin xyz="0.02237 -0.05583 0.00000" rpy="0 0 0"/><geometry><box size="0.04474 0.01125 0.01125"/></geometry></visual>
    <collision><origin xyz="0.02237 -0.05583 0.00000" rpy="0 0 0"/><geometry><box size="0.04474 0.01125 0.01125"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.18046 0.00000 0.21961" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27277" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.01043" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
