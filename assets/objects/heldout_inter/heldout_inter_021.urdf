<?xml version="1.0"?>
<robot name="heldout_inter_021">
  <link name="base">
    <inertial><origin xyz="-0.03190 0.00000 0.21744" rpy="0 0 0"/><mass value="9.16114"/><inertia ixx="0.323190" ixy="0" ixz="0" iyy="0.331771" iyz="0" izz="0.336389"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.44928" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.44928" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22418 0.22839" rpy="0 0 0"/><geometry><box size="0.47533 0.01500 0.45678"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22418 0.22839" rpy="0 0 0"/><geometry><box size="0.47533 0.01500 0.45678"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22418 0.22839" rpy="0 0 0"/><geometry><box size="0.47533 0.01500 0.45678"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22418 0.22839" rpy="0 0 0"/><geometry><box size="0.47533 0.01500 0.45678"/></geometry></collision>
    <visual><origin xyz="-0.23016 0.00000 0.22839" rpy="0 0 0"/><geometry><box size="0.01500 0.46335 0.45678"/></geometry></visual>
    <collision><origin xyz="-0.23016 0.00000 0.22839" rpy="0 0 0"/><geometry><box size="0.01500 0.46335 0.45678"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.10665" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.10665" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.27421" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.27421" rpy="0 0 0"/><geometry><box size="0.47533 0.46335 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.22654 0.00000 -0.02582" rpy="0 0 0"/><mass value="3.14718"/><inertia ixx="0.054135" ixy="0" ixz="0" iyy="0.058974" iyz="0" izz="0.101532"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42935 0.14857"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42935 0.14857"/></geometry></collision>
    <visual><origin xyz="-0.23266 0.00000 -0.05878" rpy="0 0 0"/><geometry><box size="0.43533 0.42335 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23266 0.00000 -0.05878" rpy="0 0 0"/><geometry><box size="0.43533 0.42335 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23266 0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></visual>
    <collision><origin xyz="-0.23266 0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></collision>
    <visual><origin xyz="-0.23266 -0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></visual>
    <collision><origin xyz="-0.23266 -0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></collision>
    <visual><origin xyz="-0.44283 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42335 0.13257"/></geometry></visual>
    <collision><origin xyz="-0.44283 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42335 0.13257"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01292 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02896"/><inertia ixx="0.000047" ixy="0" ixz="0" iyy="0.000002" iyz="0" izz="0.000048"/></inertial>
    <visual><origin xyz="0.01292 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02583 0.13874 0.01155"/></geometry></visual>
    <collision><origin xyz="0.01292 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.02583 0.13874 0.01155"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.22654 0.00000 -0.02582" rpy="0 0 0"/><mass value="3.14718"/><inertia ixx="0.054135" ixy="0" ixz="0" iyy="0.058974" iyz="0" izz="0.101532"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42935 0.14857"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42935 0.14857"/></geometry></collision>
    <visual><origin xyz="-0.23266 0.00000 -0.05878" rpy="0 0 0"/><geometry><box size="0.43533 0.42335 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23266 0.00000 -0.05878" rpy="0 0 0"/><geometry><box size="0.43533 0.42335 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23266 0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></visual>
    <collision><origin xyz="-0.23266 0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></collision>
    <visual><origin xyz="-0.23266 -0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></visual>
    <collision><origin xyz="-0.23266 -0.20418 0.00000" rpy="0 0 0"/><geometry><box size="0.43533 0.01500 0.13257"/></geometry></collision>
    <visual><origin xyz="-0.44283 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42335 0.13257"/></geometry></visual>
    <collision><origin xyz="-0.44283 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.42335 0.13257"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01583 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03340"/><inertia ixx="0.000080" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000083"/></inertial>
    <visual><origin xyz="0.01583 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03166 0.16935 0.00890"/></geometry></visual>
    <collision><origin xyz="0.01583 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03166 0.16935 0.00890"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23766 0.00000 0.19043" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37003" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.05628" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.23766 0.00000 0.35799" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37003" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.05628" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
