<?xml version="1.0"?>
<robot name="heldout_intra_009">
  <link name="base">
    <inertial><origin xyz="-0.03064 0.00000 0.24601" rpy="0 0 0"/><mass value="10.78721"/><inertia ixx="0.522029" ixy="0" ixz="0" iyy="0.386368" iyz="0" izz="0.416307"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.51567" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.51567" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.26954 0.26159" rpy="0 0 0"/><geometry><box size="0.39509 0.01500 0.52317"/></geometry></visual>
    <collision><origin xyz="0.00000 0.26954 0.26159" rpy="0 0 0"/><geometry><box size="0.39509 0.01500 0.52317"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.26954 0.26159" rpy="0 0 0"/><geometry><box size="0.39509 0.01500 0.52317"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.26954 0.26159" rpy="0 0 0"/><geometry><box size="0.39509 0.01500 0.52317"/></geometry></collision>
    <visual><origin xyz="-0.19005 0.00000 0.26159" rpy="0 0 0"/><geometry><box size="0.01500 0.55409 0.52317"/></geometry></visual>
    <collision><origin xyz="-0.19005 0.00000 0.26159" rpy="0 0 0"/><geometry><box size="0.01500 0.55409 0.52317"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07434" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07434" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.21895" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.21895" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.36356" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.36356" rpy="0 0 0"/><geometry><box size="0.39509 0.55409 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.18599 0.00000 -0.02260" rpy="0 0 0"/><mass value="2.86553"/><inertia ixx="0.068359" ixy="0" ixz="0" iyy="0.036475" iyz="0" izz="0.097299"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52009 0.12561"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52009 0.12561"/></geometry></collision>
    <visual><origin xyz="-0.19255 0.00000 -0.04731" rpy="0 0 0"/><geometry><box size="0.35509 0.51409 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19255 0.00000 -0.04731" rpy="0 0 0"/><geometry><box size="0.35509 0.51409 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19255 0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.19255 0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></collision>
    <visual><origin xyz="-0.19255 -0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.19255 -0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></collision>
    <visual><origin xyz="-0.36259 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51409 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.36259 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51409 0.10961"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01549 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01352"/><inertia ixx="0.000004" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.01549 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01409" length="0.03099"/></geometry></visual>
    <collision><origin xyz="0.01549 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01409" length="0.03099"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.18599 0.00000 -0.02260" rpy="0 0 0"/><mass value="2.86553"/><inertia ixx="0.068359" ixy="0" ixz="0" iyy="0.036475" iyz="0" izz="0.097299"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52009 0.12561"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52009 0.12561"/></geometry></collision>
    <visual><origin xyz="-0.19255 0.00000 -0.04731" rpy="0 0 0"/><geometry><box size="0.35509 0.51409 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19255 0.00000 -0.04731" rpy="0 0 0"/><geometry><box size="0.35509 0.51409 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19255 0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.19255 0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></collision>
    <visual><origin xyz="-0.19255 -0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.19255 -0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></collision>
    <visual><origin xyz="-0.36259 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51409 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.36259 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51409 0.10961"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01897 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03135"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.01897 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01938" length="0.03794"/></geometry></visual>
    <collision><origin xyz="0.01897 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01938" length="0.03794"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.18599 0.00000 -0.02260" rpy="0 0 0"/><mass value="2.86553"/><inertia ixx="0.068359" ixy="0" ixz="0" iyy="0.036475" iyz="0" izz="0.097299"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52009 0.12561"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52009 0.12561"/></geometry></collision>
    <visual><origin xyz="-0.19255 0.00000 -0.04731" rpy="0 0 0"/><geometry><box size="0.35509 0.51409 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19255 0.00000 -0.04731" rpy="0 0 0"/><geometry><box size="0.35509 0.51409 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19255 0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.19255 0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></collision>
    <visual><origin xyz="-0.19255 -0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.19255 -0.24954 0.00000" rpy="0 0 0"/><geometry><box size="0.35509 0.01500 0.10961"/></geometry></collision>
    <visual><origin xyz="-0.36259 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51409 0.10961"/></geometry></visual>
    <collision><origin xyz="-0.36259 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.51409 0.10961"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.01697 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02841"/><inertia ixx="0.000008" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000008"/></inertial>
    <visual><origin xyz="0.01697 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01951" length="0.03394"/></geometry></visual>
    <collision><origin xyz="0.01697 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01951" length="0.03394"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.19755 0.00000 0.14665" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30183" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.03029" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.19755 0.00000 0.29126" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30183" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.02115" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.19755 0.00000 0.43587" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30183" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.01988" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
