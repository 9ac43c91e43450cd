<?xml version="1.0"?>
<robot name="heldout_intra_021">
  <link name="base">
    <inertial><origin xyz="-0.03917 0.00000 0.35944" rpy="0 0 0"/><mass value="14.59956"/><inertia ixx="1.121967" ixy="0" ixz="0" iyy="0.893986" iyz="0" izz="0.689370"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.73087" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.73087" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.29950 0.36918" rpy="0 0 0"/><geometry><box size="0.43545 0.01500 0.73837"/></geometry></visual>
    <collision><origin xyz="0.00000 0.29950 0.36918" rpy="0 0 0"/><geometry><box size="0.43545 0.01500 0.73837"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.29950 0.36918" rpy="0 0 0"/><geometry><box size="0.43545 0.01500 0.73837"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.29950 0.36918" rpy="0 0 0"/><geometry><box size="0.43545 0.01500 0.73837"/></geometry></collision>
    <visual><origin xyz="-0.21023 0.00000 0.36918" rpy="0 0 0"/><geometry><box size="0.01500 0.61401 0.73837"/></geometry></visual>
    <collision><origin xyz="-0.21023 0.00000 0.36918" rpy="0 0 0"/><geometry><box size="0.01500 0.61401 0.73837"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.14777" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.14777" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.33964" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.33964" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.53150" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.53150" rpy="0 0 0"/><geometry><box size="0.43545 0.61401 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.20636 0.00000 -0.02974" rpy="0 0 0"/><mass value="4.06023"/><inertia ixx="0.123935" ixy="0" ixz="0" iyy="0.067113" iyz="0" izz="0.170827"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58001 0.17287"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58001 0.17287"/></geometry></collision>
    <visual><origin xyz="-0.21273 0.00000 -0.07093" rpy="0 0 0"/><geometry><box size="0.39545 0.57401 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.21273 0.00000 -0.07093" rpy="0 0 0"/><geometry><box size="0.39545 0.57401 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.21273 0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.21273 0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></collision>
    <visual><origin xyz="-0.21273 -0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.21273 -0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></collision>
    <visual><origin xyz="-0.40295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.57401 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.40295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.57401 0.15687"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01738 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01226"/><inertia ixx="0.000003" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000003"/></inertial>
    <visual><origin xyz="0.01738 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01266" length="0.03476"/></geometry></visual>
    <collision><origin xyz="0.01738 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01266" length="0.03476"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.20636 0.00000 -0.02974" rpy="0 0 0"/><mass value="4.06023"/><inertia ixx="0.123935" ixy="0" ixz="0" iyy="0.067113" iyz="0" izz="0.170827"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58001 0.17287"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58001 0.17287"/></geometry></collision>
    <visual><origin xyz="-0.21273 0.00000 -0.07093" rpy="0 0 0"/><geometry><box size="0.39545 0.57401 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.21273 0.00000 -0.07093" rpy="0 0 0"/><geometry><box size="0.39545 0.57401 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.21273 0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.21273 0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></collision>
    <visual><origin xyz="-0.21273 -0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.21273 -0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></collision>
    <visual><origin xyz="-0.40295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.57401 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.40295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.57401 0.15687"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01780 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01931"/><inertia ixx="0.000005" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000005"/></inertial>
    <visual><origin xyz="0.01780 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01571" length="0.03560"/></geometry></visual>
    <collision><origin xyz="0.01780 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01571" length="0.03560"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.20636 0.00000 -0.02974" rpy="0 0 0"/><mass value="4.06023"/><inertia ixx="0.123935" ixy="0" ixz="0" iyy="0.067113" iyz="0" izz="0.170827"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58001 0.17287"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58001 0.17287"/></geometry></collision>
    <visual><origin xyz="-0.21273 0.00000 -0.07093" rpy="0 0 0"/><geometry><box size="0.39545 0.57401 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.21273 0.00000 -0.07093" rpy="0 0 0"/><geometry><box size="0.39545 0.57401 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.21273 0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.21273 0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></collision>
    <visual><origin xyz="-0.21273 -0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.21273 -0.27950 0.00000" rpy="0 0 0"/><geometry><box size="0.39545 0.01500 0.15687"/></geometry></collision>
    <visual><origin xyz="-0.40295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.57401 0.15687"/></geometry></visual>
    <collision><origin xyz="-0.40295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.57401 0.15687"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.02203 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03098"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.02203 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01788" length="0.04406"/></geometry></visual>
    <collision><origin xyz="0.02203 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01788" length="0.04406"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21773 0.00000 0.24370" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33613" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.01338" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.21773 0.00000 0.43557" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33613" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.01571" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.21773 0.00000 0.62744" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.33613" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.00873" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
