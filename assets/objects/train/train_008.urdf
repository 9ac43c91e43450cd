<?xml version="1.0"?>
<robot name="train_008">
  <link name="base">
    <inertial><origin xyz="-0.03600 0.00000 0.34961" rpy="0 0 0"/><mass value="11.73242"/><inertia ixx="0.771964" ixy="0" ixz="0" iyy="0.651053" iyz="0" izz="0.417146"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.70972" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.70972" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.25478 0.35861" rpy="0 0 0"/><geometry><box size="0.38922 0.01500 0.71722"/></geometry></visual>
    <collision><origin xyz="0.00000 0.25478 0.35861" rpy="0 0 0"/><geometry><box size="0.38922 0.01500 0.71722"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.25478 0.35861" rpy="0 0 0"/><geometry><box size="0.38922 0.01500 0.71722"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.25478 0.35861" rpy="0 0 0"/><geometry><box size="0.38922 0.01500 0.71722"/></geometry></collision>
    <visual><origin xyz="-0.18711 0.00000 0.35861" rpy="0 0 0"/><geometry><box size="0.01500 0.52456 0.71722"/></geometry></visual>
    <collision><origin xyz="-0.18711 0.00000 0.35861" rpy="0 0 0"/><geometry><box size="0.01500 0.52456 0.71722"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.14373" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.14373" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.32989" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.32989" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.51606" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.51606" rpy="0 0 0"/><geometry><box size="0.38922 0.52456 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.18335 0.00000 -0.02679" rpy="0 0 0"/><mass value="3.22539"/><inertia ixx="0.072193" ixy="0" ixz="0" iyy="0.043167" iyz="0" izz="0.100339"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49056 0.16716"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49056 0.16716"/></geometry></collision>
    <visual><origin xyz="-0.18961 0.00000 -0.06808" rpy="0 0 0"/><geometry><box size="0.34922 0.48456 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18961 0.00000 -0.06808" rpy="0 0 0"/><geometry><box size="0.34922 0.48456 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18961 0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.18961 0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></collision>
    <visual><origin xyz="-0.18961 -0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.18961 -0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></collision>
    <visual><origin xyz="-0.35672 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48456 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.35672 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48456 0.15116"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04013 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02101"/><inertia ixx="0.000029" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000034"/></inertial>
    <visual><origin xyz="0.04810 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01282 0.12914 0.01282"/></geometry></visual>
    <collision><origin xyz="0.04810 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01282 0.12914 0.01282"/></geometry></collision>
    <visual><origin xyz="0.02084 0.05175 0.00000" rpy="0 0 0"/><geometry><box size="0.04169 0.01026 0.01026"/></geometry></visual>
    <collision><origin xyz="0.02084 0.05175 0.00000" rpy="0 0 0"/><geometry><box size="0.04169 0.01026 0.01026"/></geometry></collision>
    <visual><origin xyz="0.02084 -0.05175 0.00000" rpy="0 0 0"/><geometry><box size="0.04169 0.01026 0.01026"/></geometry></visual>
    <collision><origin xyz="0.02084 -0.05175 0.00000" rpy="0 0 0"/><geometry><box size="0.04169 0.01026 0.01026"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.18335 0.00000 -0.02679" rpy="0 0 0"/><mass value="3.22539"/><inertia ixx="0.072193" ixy="0" ixz="0" iyy="0.043167" iyz="0" izz="0.100339"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49056 0.16716"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49056 0.16716"/></geometry></collision>
    <visual><origin xyz="-0.18961 0.00000 -0.06808" rpy="0 0 0"/><geometry><box size="0.34922 0.48456 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18961 0.00000 -0.06808" rpy="0 0 0"/><geometry><box size="0.34922 0.48456 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18961 0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.18961 0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></collision>
    <visual><origin xyz="-0.18961 -0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.18961 -0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></collision>
    <visual><origin xyz="-0.35672 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48456 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.35672 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48456 0.15116"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.04192 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02372"/><inertia ixx="0.000041" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000047"/></inertial>
    <visual><origin xyz="0.04972 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01303 0.14426 0.01303"/></geometry></visual>
    <collision><origin xyz="0.04972 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01303 0.14426 0.01303"/></geometry></collision>
    <visual><origin xyz="0.02160 0.05910 0.00000" rpy="0 0 0"/><geometry><box size="0.04320 0.01043 0.01043"/></geometry></visual>
    <collision><origin xyz="0.02160 0.05910 0.00000" rpy="0 0 0"/><geometry><box size="0.04320 0.01043 0.01043"/></geometry></collision>
    <visual><origin xyz="0.02160 -0.05910 0.00000" rpy="0 0 0"/><geometry><box size="0.04320 0.01043 0.01043"/></geometry></visual>
    <collision><origin xyz="0.02160 -0.05910 0.00000" rpy="0 0 0"/><geometry><box size="0.04320 0.01043 0.01043"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.18335 0.00000 -0.02679" rpy="0 0 0"/><mass value="3.22539"/><inertia ixx="0.072193" ixy="0" ixz="0" iyy="0.043167" iyz="0" izz="0.100339"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49056 0.16716"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49056 0.16716"/></geometry></collision>
    <visual><origin xyz="-0.18961 0.00000 -0.06808" rpy="0 0 0"/><geometry><box size="0.34922 0.48456 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.18961 0.00000 -0.06808" rpy="0 0 0"/><geometry><box size="0.34922 0.48456 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.18961 0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.18961 0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></collision>
    <visual><origin xyz="-0.18961 -0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.18961 -0.23478 0.00000" rpy="0 0 0"/><geometry><box size="0.34922 0.01500 0.15116"/></geometry></collision>
    <visual><origin xyz="-0.35672 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48456 0.15116"/></geometry></visual>
    <collision><origin xyz="-0.35672 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.48456 0.15116"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.04302 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04064"/><inertia ixx="0.000059" ixy="0" ixz="0" iyy="0.000014" iyz="0" izz="0.000070"/></inertial>
    <visual><origin xyz="0.05211 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01768 0.13030 0.01768"/></geometry></visual>
    <collision><origin xyz="0.05211 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01768 0.13030 0.01768"/></geometry></collision>
    <visual><origin xyz="0.02163 0.04747 0.00000" rpy="0 0 0"/><geometry><box size="0.04326 0.01415 0.01415"/></geometry></visual>
    <collision><origin xyz="0.02163 0.04747 0.00000" rpy="0 0 0"/><geometry><box size="0.04326 0.01415 0.01415"/></geometry></collision>
    <visual><origin xyz="0.02163 -0.04747 0.00000" rpy="0 0 0"/><geometry><box size="0.04326 0.01415 0.01415"/></geometry></visual>
    <collision><origin xyz="0.02163 -0.04747 0.00000" rpy="0 0 0"/><geometry><box size="0.04326 0.01415 0.01415"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.19461 0.00000 0.23681" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.29684" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.02020" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.19461 0.00000 0.42298" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.29684" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.02536" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.19461 0.00000 0.60914" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.29684" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 -0.00254" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
