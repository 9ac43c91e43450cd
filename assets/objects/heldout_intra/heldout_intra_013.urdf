<?xml version="1.0"?>
<robot name="heldout_intra_013">
  <link name="base">
    <inertial><origin xyz="-0.03877 0.00000 0.33729" rpy="0 0 0"/><mass value="15.01503"/><inertia ixx="1.081198" ixy="0" ixz="0" iyy="0.914510" iyz="0" izz="0.722665"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.70574" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.70574" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29057 0.35662" rpy="0 0 0"/><geometry><box size="0.47135 0.01500 0.71324"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29057 0.35662" rpy="0 0 0"/><geometry><box size="0.47135 0.01500 0.71324"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29057 0.35662" rpy="0 0 0"/><geometry><box size="0.47135 0.01500 0.71324"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29057 0.35662" rpy="0 0 0"/><geometry><box size="0.47135 0.01500 0.71324"/></geometry></collision>
    <visual><origin xyz="-0.22817 0.00000 0.35662" rpy="0 0 0"/><geometry><box size="0.01500 0.59614 0.71324"/></geometry></visual>
    <collision><origin xyz="-0.22817 0.00000 0.35662" rpy="0 0 0"/><geometry><box size="0.01500 0.59614 0.71324"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09976" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09976" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.29925" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.29925" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.49874" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.49874" rpy="0 0 0"/><geometry><box size="0.47135 0.59614 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22441 0.00000 -0.03120" rpy="0 0 0"/><mass value="4.31058"/><inertia ixx="0.125216" ixy="0" ixz="0" iyy="0.083267" iyz="0" izz="0.185078"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56214 0.18049"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56214 0.18049"/></geometry></collision>
    <visual><origin xyz="-0.23067 0.00000 -0.07475" rpy="0 0 0"/><geometry><box size="0.43135 0.55614 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23067 0.00000 -0.07475" rpy="0 0 0"/><geometry><box size="0.43135 0.55614 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23067 0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.23067 0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></collision>
    <visual><origin xyz="-0.23067 -0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.23067 -0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></collision>
    <visual><origin xyz="-0.43885 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55614 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.43885 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55614 0.16449"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01893 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02861"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.01893 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01854" length="0.03786"/></geometry></visual>
    <collision><origin xyz="0.01893 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01854" length="0.03786"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.22441 0.00000 -0.03120" rpy="0 0 0"/><mass value="4.31058"/><inertia ixx="0.125216" ixy="0" ixz="0" iyy="0.083267" iyz="0" izz="0.185078"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56214 0.18049"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56214 0.18049"/></geometry></collision>
    <visual><origin xyz="-0.23067 0.00000 -0.07475" rpy="0 0 0"/><geometry><box size="0.43135 0.55614 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23067 0.00000 -0.07475" rpy="0 0 0"/><geometry><box size="0.43135 0.55614 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23067 0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.23067 0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></collision>
    <visual><origin xyz="-0.23067 -0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.23067 -0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></collision>
    <visual><origin xyz="-0.43885 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55614 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.43885 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55614 0.16449"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01931 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02368"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01931 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01670" length="0.03863"/></geometry></visual>
    <collision><origin xyz="0.01931 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01670" length="0.03863"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.22441 0.00000 -0.03120" rpy="0 0 0"/><mass value="4.31058"/><inertia ixx="0.125216" ixy="0" ixz="0" iyy="0.083267" iyz="0" izz="0.185078"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56214 0.18049"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.56214 0.18049"/></geometry></collision>
    <visual><origin xyz="-0.23067 0.00000 -0.07475" rpy="0 0 0"/><geometry><box size="0.43135 0.55614 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23067 0.00000 -0.07475" rpy="0 0 0"/><geometry><box size="0.43135 0.55614 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23067 0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.23067 0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></collision>
    <visual><origin xyz="-0.23067 -0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.23067 -0.27057 0.00000" rpy="0 0 0"/><geometry><box size="0.43135 0.01500 0.16449"/></geometry></collision>
    <visual><origin xyz="-0.43885 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55614 0.16449"/></geometry></visual>
    <collision><origin xyz="-0.43885 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.55614 0.16449"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.02197 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01969"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.02197 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01427" length="0.04395"/></geometry></visual>
    <collision><origin xyz="0.02197 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01427" length="0.04395"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23567 0.00000 0.19950" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.36665" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.02609" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.23567 0.00000 0.39900" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.36665" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.04079" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.23567 0.00000 0.59849" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.36665" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.02398" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
