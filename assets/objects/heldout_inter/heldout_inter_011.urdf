<?xml version="1.0"?>
<robot name="heldout_inter_011">
  <link name="base">
    <inertial><origin xyz="-0.04113 0.00000 0.28357" rpy="0 0 0"/><mass value="12.56768"/><inertia ixx="0.774725" ixy="0" ixz="0" iyy="0.681429" iyz="0" izz="0.584933"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.63743" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.63743" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.27702 0.32246" rpy="0 0 0"/><geometry><box size="0.48447 0.01500 0.64493"/></geometry></visual>
    <collision><origin xyz="0.00000 0.27702 0.32246" rpy="0 0 0"/><geometry><box size="0.48447 0.01500 0.64493"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.27702 0.32246" rpy="0 0 0"/><geometry><box size="0.48447 0.01500 0.64493"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.27702 0.32246" rpy="0 0 0"/><geometry><box size="0.48447 0.01500 0.64493"/></geometry></collision>
    <visual><origin xyz="-0.23474 0.00000 0.32246" rpy="0 0 0"/><geometry><box size="0.01500 0.56903 0.64493"/></geometry></visual>
    <collision><origin xyz="-0.23474 0.00000 0.32246" rpy="0 0 0"/><geometry><box size="0.01500 0.56903 0.64493"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.09005" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.09005" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.25938" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.25938" rpy="0 0 0"/><geometry><box size="0.48447 0.56903 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.23088 0.00000 -0.02772" rpy="0 0 0"/><mass value="3.79535"/><inertia ixx="0.097685" ixy="0" ixz="0" iyy="0.073919" iyz="0" izz="0.157310"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53503 0.15033"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53503 0.15033"/></geometry></collision>
    <visual><origin xyz="-0.23724 0.00000 -0.05966" rpy="0 0 0"/><geometry><box size="0.44447 0.52903 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.23724 0.00000 -0.05966" rpy="0 0 0"/><geometry><box size="0.44447 0.52903 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.23724 0.25702 0.00000" rpy="0 0 0"/><geometry><box size="0.44447 0.01500 0.13433"/></geometry></visual>
    <collision><origin xyz="-0.23724 0.25702 0.00000" rpy="0 0 0"/><geometry><box size="0.44447 0.01500 0.13433"/></geometry></collision>
    <visual><origin xyz="-0.23724 -0.25702 0.00000" rpy="0 0 0"/><geometry><box size="0.44447 0.01500 0.13433"/></geometry></visual>
    <collision><origin xyz="-0.23724 -0.25702 0.00000" rpy="0 0 0"/><geometry><box size="0.44447 0.01500 0.13433"/></geometry></collision>
    <visual><origin xyz="-0.45197 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52903 0.13433"/></geometry></visual>
    <collision><origin xyz="-0.45197 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.52903 0.13433"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.02185 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02277"/><inertia ixx="0.000006" ixy="0" ixz="0" iyy="0.000006" iyz="0" izz="0.000006"/></inertial>
    <visual><origin xyz="0.02185 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01539" length="0.04370"/></geometry></visual>
    <collision><origin xyz="0.02185 0.00000 0.00000" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.01539" length="0.04370"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 -0.28252 0.18528" rpy="0 0 0"/><mass value="1.55334"/><inertia ixx="0.058719" ixy="0" ixz="0" iyy="0.017421" iyz="0" izz="0.041356"/></inertial>
    <visual><origin xyz="0.00750 -0.28252 0.18528" rpy="0 0 0"/><geometry><box size="0.01500 0.56503 0.36655"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.28252 0.18528" rpy="0 0 0"/><geometry><box size="0.01500 0.56503 0.36655"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03665 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01724"/><inertia ixx="0.000017" ixy="0" ixz="0" iyy="0.000021" iyz="0" izz="0.000004"/></inertial>
    <visual><origin xyz="0.04449 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01247 0.01247 0.10943"/></geometry></visual>
    <collision><origin xyz="0.04449 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01247 0.01247 0.10943"/></geometry></collision>
    <visual><origin xyz="0.01913 0.00000 0.04225" rpy="0 0 0"/><geometry><box size="0.03826 0.00998 0.00998"/></geometry></visual>
    <collision><origin xyz="0.01913 0.00000 0.04225" rpy="0 0 0"/><geometry><box size="0.03826 0.00998 0.00998"/></geometry></collision>
    <visual><origin xyz="0.01913 0.00000 -0.04225" rpy="0 0 0"/><geometry><box size="0.03826 0.00998 0.00998"/></geometry></visual>
    <collision><origin xyz="0.01913 0.00000 -0.04225" rpy="0 0 0"/><geometry><box size="0.03826 0.00998 0.00998"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.24224 0.00000 0.17471" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.37780" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.00232" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.24224 0.28452 0.25938" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 -0.50425 0.17755" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
