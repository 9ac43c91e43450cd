<?xml version="1.0"?>
<robot name="train_013">
  <link name="base">
    <inertial><origin xyz="-0.03378 0.00000 0.16536" rpy="0 0 0"/><mass value="8.00304"/><inertia ixx="0.294109" ixy="0" ixz="0" iyy="0.230099" iyz="0" izz="0.366035"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47585 0.56781 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47585 0.56781 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.33686" rpy="0 0 0"/><geometry><box size="0.47585 0.56781 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.33686" rpy="0 0 0"/><geometry><box size="0.47585 0.56781 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.27641 0.17218" rpy="0 0 0"/><geometry><box size="0.47585 0.01500 0.34436"/></geometry></visual>
    <collision><origin xyz="0.00000 0.27641 0.17218" rpy="0 0 0"/><geometry><box size="0.47585 0.01500 0.34436"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.27641 0.17218" rpy="0 0 0"/><geometry><box size="0.47585 0.01500 0.34436"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.27641 0.17218" rpy="0 0 0"/><geometry><box size="0.47585 0.01500 0.34436"/></geometry></collision>
    <visual><origin xyz="-0.23042 0.00000 0.17218" rpy="0 0 0"/><geometry><box size="0.01500 0.56781 0.34436"/></geometry></visual>
    <collision><origin xyz="-0.23042 0.00000 0.17218" rpy="0 0 0"/><geometry><box size="0.01500 0.56781 0.34436"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.13852" rpy="0 0 0"/><geometry><box size="0.47585 0.56781 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.13852" rpy="0 0 0"/><geometry><box size="0.47585 0.56781 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22668 0.00000 -0.03001" rpy="0 0 0"/><mass value="4.04905"/><inertia ixx="0.106113" ixy="0" ixz="0" iyy="0.078549" iyz="0" izz="0.164736"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53381 0.17184"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53381 0.17184"/></geometry></collision>
    <visual><origin xyz="-0.23292 0.00000 -0.07042" rpy="0 0 0"/><geometry><box size="0.43585 0.52781 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23292 0.00000 -0.07042" rpy="0 0 0"/><geometry><box size="0.43585 0.52781 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23292 0.25641 0.00000" rpy="0 0 0"/><geometry><box size="0.43585 0.01500 0.15584"/></geometry></visual>
    <collision><origin xyz="-0.23292 0.25641 0.00000" rpy="0 0 0"/><geometry><box size="0.43585 0.01500 0.15584"/></geometry></collision>
    <visual><origin xyz="-0.23292 -0.25641 0.00000" rpy="0 0 0"/><geometry><box size="0.43585 0.01500 0.15584"/></geometry></visual>
    <collision><origin xyz="-0.23292 -0.25641 0.00000" rpy="0 0 0"/><geometry><box size="0.43585 0.01500 0.15584"/></geometry></collision>
    <visual><origin xyz="-0.44335 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52781 0.15584"/></geometry></visual>
    <collision><origin xyz="-0.44335 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52781 0.15584"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01580 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02252"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01580 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01800" length="0.03159"/></geometry></visual>
    <collision><origin xyz="0.01580 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01800" length="0.03159"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23792 0.00000 0.23394" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37047" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.02313" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
