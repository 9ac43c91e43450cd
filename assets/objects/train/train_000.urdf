<?xml version="1.0"?>
<robot name="train_000">
  <link name="base">
    <inertial><origin xyz="-0.03660 0.00000 0.25081" rpy="0 0 0"/><mass value="10.92845"/><inertia ixx="0.566002" ixy="0" ixz="0" iyy="0.438432" iyz="0" izz="0.489520"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.52420" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.52420" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.28353 0.26585" rpy="0 0 0"/><geometry><box size="0.44578 0.01500 0.53170"/></geometry></visual>
    <collision><origin xyz="0.00000 0.28353 0.26585" rpy="0 0 0"/><geometry><box size="0.44578 0.01500 0.53170"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.28353 0.26585" rpy="0 0 0"/><geometry><box size="0.44578 0.01500 0.53170"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.28353 0.26585" rpy="0 0 0"/><geometry><box size="0.44578 0.01500 0.53170"/></geometry></collision>
    <visual><origin xyz="-0.21539 0.00000 0.26585" rpy="0 0 0"/><geometry><box size="0.01500 0.58206 0.53170"/></geometry></visual>
    <collision><origin xyz="-0.21539 0.00000 0.26585" rpy="0 0 0"/><geometry><box size="0.01500 0.58206 0.53170"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11187" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11187" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.31428" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.31428" rpy="0 0 0"/><geometry><box size="0.44578 0.58206 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21164 0.00000 -0.03064" rpy="0 0 0"/><mass value="4.10320"/><inertia ixx="0.114211" ixy="0" ixz="0" iyy="0.072044" iyz="0" izz="0.163249"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54806 0.18341"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54806 0.18341"/></geometry></collision>
    <visual><origin xyz="-0.21789 0.00000 -0.07621" rpy="0 0 0"/><geometry><box size="0.40578 0.54206 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.21789 0.00000 -0.07621" rpy="0 0 0"/><geometry><box size="0.40578 0.54206 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.21789 0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></visual>
    <collision><origin xyz="-0.21789 0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></collision>
    <visual><origin xyz="-0.21789 -0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></visual>
    <collision><origin xyz="-0.21789 -0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></collision>
    <visual><origin xyz="-0.41328 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54206 0.16741"/></geometry></visual>
    <collision><origin xyz="-0.41328 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54206 0.16741"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03856 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04116"/><inertia ixx="0.000075" ixy="0" ixz="0" iyy="0.000011" iyz="0" izz="0.000084"/></inertial>
    <visual><origin xyz="0.04500 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01743 0.14715 0.01743"/></geometry></visual>
    <collision><origin xyz="0.04500 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01743 0.14715 0.01743"/></geometry></collision>
    <visual><origin xyz="0.01814 0.05615 0.00000" rpy="0 0 0"/><geometry><box size="0.03629 0.01394 0.01394"/></geometry></visual>
    <collision><origin xyz="0.01814 0.05615 0.00000" rpy="0 0 0"/><geometry><box size="0.03629 0.01394 0.01394"/></geometry></collision>
    <visual><origin xyz="0.01814 -0.05615 0.00000" rpy="0 0 0"/><geometry><box size="0.03629 0.01394 0.01394"/></geometry></visual>
    <collision><origin xyz="0.01814 -0.05615 0.00000" rpy="0 0 0"/><geometry><box size="0.03629 0.01394 0.01394"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.21164 0.00000 -0.03064" rpy="0 0 0"/><mass value="4.10320"/><inertia ixx="0.114211" ixy="0" ixz="0" iyy="0.072044" iyz="0" izz="0.163249"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54806 0.18341"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54806 0.18341"/></geometry></collision>
    <visual><origin xyz="-0.21789 0.00000 -0.07621" rpy="0 0 0"/><geometry><box size="0.40578 0.54206 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.21789 0.00000 -0.07621" rpy="0 0 0"/><geometry><box size="0.40578 0.54206 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.21789 0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></visual>
    <collision><origin xyz="-0.21789 0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></collision>
    <visual><origin xyz="-0.21789 -0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></visual>
    <collision><origin xyz="-0.21789 -0.26353 0.00000" rpy="0 0 0"/><geometry><box size="0.40578 0.01500 0.16741"/></geometry></collision>
    <visual><origin xyz="-0.41328 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54206 0.16741"/></geometry></visual>
    <collision><origin xyz="-0.41328 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.54206 0.16741"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03277 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02447"/><inertia ixx="0.000024" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000028"/></inertial>
    <visual><origin xyz="0.03922 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01544 0.10636 0.01544"/></geometry></visual>
    <collision><origin xyz="0.03922 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01544 0.10636 0.01544"/></geometry></collision>
    <visual><origin xyz="0.01575 0.03774 0.00000" rpy="0 0 0"/><geometry><box size="0.03150 0.01235 0.01235"/></geometry></visual>
    <collision><origin xyz="0.01575 0.03774 0.00000" rpy="0 0 0"/><geometry><box size="0.03150 0.01235 0.01235"/></geometry></collision>
    <visual><origin xyz="0.01575 -0.03774 0.00000" rpy="0 0 0"/><geometry><box size="0.03150 0.01235 0.01235"/></geometry></visual>
    <collision><origin xyz="0.01575 -0.03774 0.00000" rpy="0 0 0"/><geometry><box size="0.03150 0.01235 0.01235"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.22289 0.00000 0.21308" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.34491" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.00617" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.22289 0.00000 0.41549" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.34491" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.02758" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
