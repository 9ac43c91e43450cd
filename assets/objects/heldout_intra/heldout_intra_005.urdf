<?xml version="1.0"?>
<robot name="heldout_intra_005">
  <link name="base">
    <inertial><origin xyz="-0.03206 0.00000 0.29543" rpy="0 0 0"/><mass value="9.88380"/><inertia ixx="0.485811" ixy="0" ixz="0" iyy="0.458940" iyz="0" izz="0.287511"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.62415" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.62415" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.21093 0.31582" rpy="0 0 0"/><geometry><box size="0.39777 0.01500 0.63165"/></geometry></visual>
    <collision><origin xyz="0.00000 0.21093 0.31582" rpy="0 0 0"/><geometry><box size="0.39777 0.01500 0.63165"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.21093 0.31582" rpy="0 0 0"/><geometry><box size="0.39777 0.01500 0.63165"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.21093 0.31582" rpy="0 0 0"/><geometry><box size="0.39777 0.01500 0.63165"/></geometry></collision>
    <visual><origin xyz="-0.19139 0.00000 0.31582" rpy="0 0 0"/><geometry><box size="0.01500 0.43686 0.63165"/></geometry></visual>
    <collision><origin xyz="-0.19139 0.00000 0.31582" rpy="0 0 0"/><geometry><box size="0.01500 0.43686 0.63165"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06872" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06872" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.25137" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.25137" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.43401" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.43401" rpy="0 0 0"/><geometry><box size="0.39777 0.43686 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.18785 0.00000 -0.02530" rpy="0 0 0"/><mass value="2.79110"/><inertia ixx="0.043977" ixy="0" ixz="0" iyy="0.038549" iyz="0" izz="0.070070"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.16364"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.16364"/></geometry></collision>
    <visual><origin xyz="-0.19389 0.00000 -0.06632" rpy="0 0 0"/><geometry><box size="0.35777 0.39686 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19389 0.00000 -0.06632" rpy="0 0 0"/><geometry><box size="0.35777 0.39686 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19389 0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.19389 0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></collision>
    <visual><origin xyz="-0.19389 -0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.19389 -0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></collision>
    <visual><origin xyz="-0.36527 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39686 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.36527 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39686 0.14764"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02038 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01722"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.02038 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01386" length="0.04075"/></geometry></visual>
    <collision><origin xyz="0.02038 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01386" length="0.04075"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.18785 0.00000 -0.02530" rpy="0 0 0"/><mass value="2.79110"/><inertia ixx="0.043977" ixy="0" ixz="0" iyy="0.038549" iyz="0" izz="0.070070"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.16364"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.16364"/></geometry></collision>
    <visual><origin xyz="-0.19389 0.00000 -0.06632" rpy="0 0 0"/><geometry><box size="0.35777 0.39686 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19389 0.00000 -0.06632" rpy="0 0 0"/><geometry><box size="0.35777 0.39686 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19389 0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.19389 0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></collision>
    <visual><origin xyz="-0.19389 -0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.19389 -0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></collision>
    <visual><origin xyz="-0.36527 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39686 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.36527 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39686 0.14764"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01836 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01398"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01836 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01316" length="0.03672"/></geometry></visual>
    <collision><origin xyz="0.01836 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01316" length="0.03672"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.18785 0.00000 -0.02530" rpy="0 0 0"/><mass value="2.79110"/><inertia ixx="0.043977" ixy="0" ixz="0" iyy="0.038549" iyz="0" izz="0.070070"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.16364"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.40286 0.16364"/></geometry></collision>
    <visual><origin xyz="-0.19389 0.00000 -0.06632" rpy="0 0 0"/><geometry><box size="0.35777 0.39686 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19389 0.00000 -0.06632" rpy="0 0 0"/><geometry><box size="0.35777 0.39686 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19389 0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.19389 0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></collision>
    <visual><origin xyz="-0.19389 -0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.19389 -0.19093 0.00000" rpy="0 0 0"/><geometry><box size="0.35777 0.01500 0.14764"/></geometry></collision>
    <visual><origin xyz="-0.36527 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39686 0.14764"/></geometry></visual>
    <collision><origin xyz="-0.36527 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.39686 0.14764"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.01832 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01439"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01832 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01336" length="0.03665"/></geometry></visual>
    <collision><origin xyz="0.01832 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01336" length="0.03665"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.19889 0.00000 0.16005" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30411" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.01235" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.19889 0.00000 0.34269" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30411" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.03325" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.19889 0.00000 0.52533" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30411" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.04003" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
