<?xml version="1.0"?>
<robot name="heldout_intra_016">
  <link name="base">
    <inertial><origin xyz="-0.03248 0.00000 0.21187" rpy="0 0 0"/><mass value="9.44388"/><inertia ixx="0.364612" ixy="0" ixz="0" iyy="0.330224" iyz="0" izz="0.365130"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.45018" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.45018" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.24441 0.22884" rpy="0 0 0"/><geometry><box size="0.45840 0.01500 0.45768"/></geometry></visual>
    <collision><origin xyz="0.00000 0.24441 0.22884" rpy="0 0 0"/><geometry><box size="0.45840 0.01500 0.45768"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.24441 0.22884" rpy="0 0 0"/><geometry><box size="0.45840 0.01500 0.45768"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.24441 0.22884" rpy="0 0 0"/><geometry><box size="0.45840 0.01500 0.45768"/></geometry></collision>
    <visual><origin xyz="-0.22170 0.00000 0.22884" rpy="0 0 0"/><geometry><box size="0.01500 0.50381 0.45768"/></geometry></visual>
    <collision><origin xyz="-0.22170 0.00000 0.22884" rpy="0 0 0"/><geometry><box size="0.01500 0.50381 0.45768"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.08044" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.08044" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26156" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26156" rpy="0 0 0"/><geometry><box size="0.45840 0.50381 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21804 0.00000 -0.02764" rpy="0 0 0"/><mass value="3.45204"/><inertia ixx="0.071056" ixy="0" ixz="0" iyy="0.061596" iyz="0" izz="0.117530"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46981 0.16212"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46981 0.16212"/></geometry></collision>
    <visual><origin xyz="-0.22420 0.00000 -0.06556" rpy="0 0 0"/><geometry><box size="0.41840 0.46381 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22420 0.00000 -0.06556" rpy="0 0 0"/><geometry><box size="0.41840 0.46381 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22420 0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></visual>
    <collision><origin xyz="-0.22420 0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></collision>
    <visual><origin xyz="-0.22420 -0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></visual>
    <collision><origin xyz="-0.22420 -0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></collision>
    <visual><origin xyz="-0.42590 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46381 0.14612"/></geometry></visual>
    <collision><origin xyz="-0.42590 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46381 0.14612"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04215 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03156"/><inertia ixx="0.000042" ixy="0" ixz="0" iyy="0.000010" iyz="0" izz="0.000051"/></inertial>
    <visual><origin xyz="0.05119 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01578 0.12569 0.01578"/></geometry></visual>
    <collision><origin xyz="0.05119 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01578 0.12569 0.01578"/></geometry></collision>
    <visual><origin xyz="0.02165 0.04707 0.00000" rpy="0 0 0"/><geometry><box size="0.04330 0.01262 0.01262"/></geometry></visual>
    <collision><origin xyz="0.02165 0.04707 0.00000" rpy="0 0 0"/><geometry><box size="0.04330 0.01262 0.01262"/></geometry></collision>
    <visual><origin xyz="0.02165 -0.04707 0.00000" rpy="0 0 0"/><geometry><box size="0.04330 0.01262 0.01262"/></geometry></visual>
    <collision><origin xyz="0.02165 -0.04707 0.00000" rpy="0 0 0"/><geometry><box size="0.04330 0.01262 0.01262"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.21804 0.00000 -0.02764" rpy="0 0 0"/><mass value="3.45204"/><inertia ixx="0.071056" ixy="0" ixz="0" iyy="0.061596" iyz="0" izz="0.117530"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46981 0.16212"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46981 0.16212"/></geometry></collision>
    <visual><origin xyz="-0.22420 0.00000 -0.06556" rpy="0 0 0"/><geometry><box size="0.41840 0.46381 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22420 0.00000 -0.06556" rpy="0 0 0"/><geometry><box size="0.41840 0.46381 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22420 0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></visual>
    <collision><origin xyz="-0.22420 0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></collision>
    <visual><origin xyz="-0.22420 -0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></visual>
    <collision><origin xyz="-0.22420 -0.22441 0.00000" rpy="0 0 0"/><geometry><box size="0.41840 0.01500 0.14612"/></geometry></collision>
    <visual><origin xyz="-0.42590 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46381 0.14612"/></geometry></visual>
    <collision><origin xyz="-0.42590 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.46381 0.14612"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03734 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03589"/><inertia ixx="0.000076" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000083"/></inertial>
    <visual><origin xyz="0.04295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01588 0.15848 0.01588"/></geometry></visual>
    <collision><origin xyz="0.04295 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01588 0.15848 0.01588"/></geometry></collision>
    <visual><origin xyz="0.01750 0.06336 0.00000" rpy="0 0 0"/><geometry><box size="0.03501 0.01270 0.01270"/></geometry></visual>
    <collision><origin xyz="0.01750 0.06336 0.00000" rpy="0 0 0"/><geometry><box size="0.03501 0.01270 0.01270"/></geometry></collision>
    <visual><origin xyz="0.01750 -0.06336 0.00000" rpy="0 0 0"/><geometry><box size="0.03501 0.01270 0.01270"/></geometry></visual>
    <collision><origin xyz="0.01750 -0.06336 0.00000" rpy="0 0 0"/><geometry><box size="0.03501 0.01270 0.01270"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.22920 0.00000 0.17100" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35564" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.02807" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.22920 0.00000 0.35212" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35564" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.01799" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
