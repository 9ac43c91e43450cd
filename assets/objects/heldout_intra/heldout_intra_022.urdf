<?xml version="1.0"?>
<robot name="heldout_intra_022">
  <link name="base">
    <inertial><origin xyz="-0.03908 0.00000 0.23872" rpy="0 0 0"/><mass value="8.06243"/><inertia ixx="0.315500" ixy="0" ixz="0" iyy="0.335936" iyz="0" izz="0.276856"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47036 0.43684 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47036 0.43684 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.52048" rpy="0 0 0"/><geometry><box size="0.47036 0.43684 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.52048" rpy="0 0 0"/><geometry><box size="0.47036 0.43684 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21092 0.26399" rpy="0 0 0"/><geometry><box size="0.47036 0.01500 0.52798"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21092 0.26399" rpy="0 0 0"/><geometry><box size="0.47036 0.01500 0.52798"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21092 0.26399" rpy="0 0 0"/><geometry><box size="0.47036 0.01500 0.52798"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21092 0.26399" rpy="0 0 0"/><geometry><box size="0.47036 0.01500 0.52798"/></geometry></collision>
    <visual><origin xyz="-0.22768 0.00000 0.26399" rpy="0 0 0"/><geometry><box size="0.01500 0.43684 0.52798"/></geometry></visual>
    <collision><origin xyz="-0.22768 0.00000 0.26399" rpy="0 0 0"/><geometry><box size="0.01500 0.43684 0.52798"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09872" rpy="0 0 0"/><geometry><box size="0.47036 0.43684 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09872" rpy="0 0 0"/><geometry><box size="0.47036 0.43684 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 -0.21642 0.20713" rpy="0 0 0"/><mass value="1.33182"/><inertia ixx="0.039473" ixy="0" ixz="0" iyy="0.018705" iyz="0" izz="0.020818"/></inertial>
    <visual><origin xyz="0.00750 -0.21642 0.20713" rpy="0 0 0"/><geometry><box size="0.01500 0.43284 0.41026"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.21642 0.20713" rpy="0 0 0"/><geometry><box size="0.01500 0.43284 0.41026"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03009 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01653"/><inertia ixx="0.000010" ixy="0" ixz="0" iyy="0.000012" iyz="0" izz="0.000003"/></inertial>
    <visual><origin xyz="0.03702 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01390 0.01390 0.08363"/></geometry></visual>
    <collision><origin xyz="0.03702 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01390 0.01390 0.08363"/></geometry></collision>
    <visual><origin xyz="0.01503 0.00000 0.02791" rpy="0 0 0"/><geometry><box size="0.03006 0.01112 0.01112"/></geometry></visual>
    <collision><origin xyz="0.01503 0.00000 0.02791" rpy="0 0 0"/><geometry><box size="0.03006 0.01112 0.01112"/></geometry></collision>
    <visual><origin xyz="0.01503 0.00000 -0.02791" rpy="0 0 0"/><geometry><box size="0.03006 0.01112 0.01112"/></geometry></visual>
    <collision><origin xyz="0.01503 0.00000 -0.02791" rpy="0 0 0"/><geometry><box size="0.03006 0.01112 0.01112"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.23518 0.21842 0.09872" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 -0.38095 0.22685" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
