<?xml version="1.0"?>
<robot name="train_009">
  <link name="base">
    <inertial><origin xyz="-0.02761 0.00000 0.19264" rpy="0 0 0"/><mass value="6.26809"/><inertia ixx="0.177406" ixy="0" ixz="0" iyy="0.155730" iyz="0" izz="0.153122"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.40761" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.40761" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.19703 0.20755" rpy="0 0 0"/><geometry><box size="0.35472 0.01500 0.41511"/></geometry></visual>
    <collision><origin xyz="0.00000 0.19703 0.20755" rpy="0 0 0"/><geometry><box size="0.35472 0.01500 0.41511"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.19703 0.20755" rpy="0 0 0"/><geometry><box size="0.35472 0.01500 0.41511"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.19703 0.20755" rpy="0 0 0"/><geometry><box size="0.35472 0.01500 0.41511"/></geometry></collision>
    <visual><origin xyz="-0.16986 0.00000 0.20755" rpy="0 0 0"/><geometry><box size="0.01500 0.40905 0.41511"/></geometry></visual>
    <collision><origin xyz="-0.16986 0.00000 0.20755" rpy="0 0 0"/><geometry><box size="0.01500 0.40905 0.41511"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07179" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07179" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.23595" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.23595" rpy="0 0 0"/><geometry><box size="0.35472 0.40905 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.16624 0.00000 -0.02213" rpy="0 0 0"/><mass value="2.24663"/><inertia ixx="0.030280" ixy="0" ixz="0" iyy="0.024298" iyz="0" izz="0.046688"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.37505 0.14516"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.37505 0.14516"/></geometry></collision>
    <visual><origin xyz="-0.17236 0.00000 -0.05708" rpy="0 0 0"/><geometry><box size="0.31472 0.36905 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17236 0.00000 -0.05708" rpy="0 0 0"/><geometry><box size="0.31472 0.36905 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17236 0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></visual>
    <collision><origin xyz="-0.17236 0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></collision>
    <visual><origin xyz="-0.17236 -0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></visual>
    <collision><origin xyz="-0.17236 -0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></collision>
    <visual><origin xyz="-0.32222 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36905 0.12916"/></geometry></visual>
    <collision><origin xyz="-0.32222 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36905 0.12916"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02174 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02846"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.02174 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01725" length="0.04348"/></geometry></visual>
    <collision><origin xyz="0.02174 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01725" length="0.04348"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.16624 0.00000 -0.02213" rpy="0 0 0"/><mass value="2.24663"/><inertia ixx="0.030280" ixy="0" ixz="0" iyy="0.024298" iyz="0" izz="0.046688"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.37505 0.14516"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.37505 0.14516"/></geometry></collision>
    <visual><origin xyz="-0.17236 0.00000 -0.05708" rpy="0 0 0"/><geometry><box size="0.31472 0.36905 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17236 0.00000 -0.05708" rpy="0 0 0"/><geometry><box size="0.31472 0.36905 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17236 0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></visual>
    <collision><origin xyz="-0.17236 0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></collision>
    <visual><origin xyz="-0.17236 -0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></visual>
    <collision><origin xyz="-0.17236 -0.17703 0.00000" rpy="0 0 0"/><geometry><box size="0.31472 0.01500 0.12916"/></geometry></collision>
    <visual><origin xyz="-0.32222 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36905 0.12916"/></geometry></visual>
    <collision><origin xyz="-0.32222 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.36905 0.12916"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01744 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02106"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.01744 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01657" length="0.03487"/></geometry></visual>
    <collision><origin xyz="0.01744 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01657" length="0.03487"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.17736 0.00000 0.15387" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26751" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.01829" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.17736 0.00000 0.31803" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.26751" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.02451" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
