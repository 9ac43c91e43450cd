<?xml version="1.0"?>
<robot name="heldout_inter_000">
  <link name="base">
    <inertial><origin xyz="-0.03950 0.00000 0.32816" rpy="0 0 0"/><mass value="15.60349"/><inertia ixx="1.206949" ixy="0" ixz="0" iyy="0.947225" iyz="0" izz="0.811214"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.71112" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.71112" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31336 0.35931" rpy="0 0 0"/><geometry><box size="0.46050 0.01500 0.71862"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31336 0.35931" rpy="0 0 0"/><geometry><box size="0.46050 0.01500 0.71862"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31336 0.35931" rpy="0 0 0"/><geometry><box size="0.46050 0.01500 0.71862"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31336 0.35931" rpy="0 0 0"/><geometry><box size="0.46050 0.01500 0.71862"/></geometry></collision>
    <visual><origin xyz="-0.22275 0.00000 0.35931" rpy="0 0 0"/><geometry><box size="0.01500 0.64172 0.71862"/></geometry></visual>
    <collision><origin xyz="-0.22275 0.00000 0.35931" rpy="0 0 0"/><geometry><box size="0.01500 0.64172 0.71862"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.05010" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.05010" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.26794" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.26794" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.48578" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.48578" rpy="0 0 0"/><geometry><box size="0.46050 0.64172 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21897 0.00000 -0.03330" rpy="0 0 0"/><mass value="4.78238"/><inertia ixx="0.162945" ixy="0" ixz="0" iyy="0.091344" iyz="0" izz="0.222775"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60772 0.19884"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60772 0.19884"/></geometry></collision>
    <visual><origin xyz="-0.22525 0.00000 -0.08392" rpy="0 0 0"/><geometry><box size="0.42050 0.60172 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22525 0.00000 -0.08392" rpy="0 0 0"/><geometry><box size="0.42050 0.60172 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22525 0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.22525 0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></collision>
    <visual><origin xyz="-0.22525 -0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.22525 -0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></collision>
    <visual><origin xyz="-0.42800 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60172 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.42800 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60172 0.18284"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.01666 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02879"/><inertia ixx="0.000027" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000030"/></inertial>
    <visual><origin xyz="0.01666 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03332 0.10605 0.01164"/></geometry></visual>
    <collision><origin xyz="0.01666 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03332 0.10605 0.01164"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.21897 0.00000 -0.03330" rpy="0 0 0"/><mass value="4.78238"/><inertia ixx="0.162945" ixy="0" ixz="0" iyy="0.091344" iyz="0" izz="0.222775"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60772 0.19884"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60772 0.19884"/></geometry></collision>
    <visual><origin xyz="-0.22525 0.00000 -0.08392" rpy="0 0 0"/><geometry><box size="0.42050 0.60172 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22525 0.00000 -0.08392" rpy="0 0 0"/><geometry><box size="0.42050 0.60172 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22525 0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.22525 0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></collision>
    <visual><origin xyz="-0.22525 -0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.22525 -0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></collision>
    <visual><origin xyz="-0.42800 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60172 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.42800 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60172 0.18284"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.01593 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03714"/><inertia ixx="0.000108" ixy="0" ixz="0" iyy="0.000003" iyz="0" izz="0.000111"/></inertial>
    <visual><origin xyz="0.01593 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03186 0.18650 0.00893"/></geometry></visual>
    <collision><origin xyz="0.01593 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03186 0.18650 0.00893"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.21897 0.00000 -0.03330" rpy="0 0 0"/><mass value="4.78238"/><inertia ixx="0.162945" ixy="0" ixz="0" iyy="0.091344" iyz="0" izz="0.222775"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60772 0.19884"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60772 0.19884"/></geometry></collision>
    <visual><origin xyz="-0.22525 0.00000 -0.08392" rpy="0 0 0"/><geometry><box size="0.42050 0.60172 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22525 0.00000 -0.08392" rpy="0 0 0"/><geometry><box size="0.42050 0.60172 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22525 0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.22525 0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></collision>
    <visual><origin xyz="-0.22525 -0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.22525 -0.29336 0.00000" rpy="0 0 0"/><geometry><box size="0.42050 0.01500 0.18284"/></geometry></collision>
    <visual><origin xyz="-0.42800 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60172 0.18284"/></geometry></visual>
    <collision><origin xyz="-0.42800 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.60172 0.18284"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.01621 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03837"/><inertia ixx="0.000065" ixy="0" ixz="0" iyy="0.000004" iyz="0" izz="0.000068"/></inertial>
    <visual><origin xyz="0.01621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03242 0.14217 0.01189"/></geometry></visual>
    <collision><origin xyz="0.01621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.03242 0.14217 0.01189"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.23025 0.00000 0.15902" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35743" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.08142" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.23025 0.00000 0.37686" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35743" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 0.08142" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.23025 0.00000 0.59470" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35743" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 0.08142" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
