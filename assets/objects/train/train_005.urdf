<?xml version="1.0"?>
<robot name="train_005">
  <link name="base">
    <inertial><origin xyz="-0.03493 0.00000 0.27320" rpy="0 0 0"/><mass value="8.72242"/><inertia ixx="0.423034" ixy="0" ixz="0" iyy="0.327448" iyz="0" izz="0.289691"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.55550" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.55550" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.24990 0.28150" rpy="0 0 0"/><geometry><box size="0.36541 0.01500 0.56300"/></geometry></visual>
    <collision><origin xyz="0.00000 0.24990 0.28150" rpy="0 0 0"/><geometry><box size="0.36541 0.01500 0.56300"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.24990 0.28150" rpy="0 0 0"/><geometry><box size="0.36541 0.01500 0.56300"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.24990 0.28150" rpy="0 0 0"/><geometry><box size="0.36541 0.01500 0.56300"/></geometry></collision>
    <visual><origin xyz="-0.17520 0.00000 0.28150" rpy="0 0 0"/><geometry><box size="0.01500 0.51481 0.56300"/></geometry></visual>
    <collision><origin xyz="-0.17520 0.00000 0.28150" rpy="0 0 0"/><geometry><box size="0.01500 0.51481 0.56300"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.14993" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.14993" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.34896" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.34896" rpy="0 0 0"/><geometry><box size="0.36541 0.51481 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.17149 0.00000 -0.02705" rpy="0 0 0"/><mass value="3.19283"/><inertia ixx="0.070133" ixy="0" ixz="0" iyy="0.039455" iyz="0" izz="0.092340"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48081 0.18004"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48081 0.18004"/></geometry></collision>
    <visual><origin xyz="-0.17770 0.00000 -0.07452" rpy="0 0 0"/><geometry><box size="0.32541 0.47481 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17770 0.00000 -0.07452" rpy="0 0 0"/><geometry><box size="0.32541 0.47481 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17770 0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></visual>
    <collision><origin xyz="-0.17770 0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></collision>
    <visual><origin xyz="-0.17770 -0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></visual>
    <collision><origin xyz="-0.17770 -0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></collision>
    <visual><origin xyz="-0.33291 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.47481 0.16404"/></geometry></visual>
    <collision><origin xyz="-0.33291 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.47481 0.16404"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01773 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02727"/><inertia ixx="0.000007" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.01773 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01870" length="0.03547"/></geometry></visual>
    <collision><origin xyz="0.01773 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01870" length="0.03547"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.17149 0.00000 -0.02705" rpy="0 0 0"/><mass value="3.19283"/><inertia ixx="0.070133" ixy="0" ixz="0" iyy="0.039455" iyz="0" izz="0.092340"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48081 0.18004"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48081 0.18004"/></geometry></collision>
    <visual><origin xyz="-0.17770 0.00000 -0.07452" rpy="0 0 0"/><geometry><box size="0.32541 0.47481 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17770 0.00000 -0.07452" rpy="0 0 0"/><geometry><box size="0.32541 0.47481 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17770 0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></visual>
    <collision><origin xyz="-0.17770 0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></collision>
    <visual><origin xyz="-0.17770 -0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></visual>
    <collision><origin xyz="-0.17770 -0.22990 0.00000" rpy="0 0 0"/><geometry><box size="0.32541 0.01500 0.16404"/></geometry></collision>
    <visual><origin xyz="-0.33291 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.47481 0.16404"/></geometry></visual>
    <collision><origin xyz="-0.33291 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.47481 0.16404"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01505 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02541"/><inertia ixx="0.000007" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000007"/></inertial>
    <visual><origin xyz="0.01505 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01960" length="0.03009"/></geometry></visual>
    <collision><origin xyz="0.01505 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01960" length="0.03009"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.18270 0.00000 0.24945" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27659" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.03031" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.18270 0.00000 0.44848" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27659" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.02732" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
