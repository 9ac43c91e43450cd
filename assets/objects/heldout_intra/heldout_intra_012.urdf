<?xml version="1.0"?>
<robot name="heldout_intra_012">
  <link name="base">
    <inertial><origin xyz="-0.03482 0.00000 0.18109" rpy="0 0 0"/><mass value="7.59314"/><inertia ixx="0.269377" ixy="0" ixz="0" iyy="0.220666" iyz="0" izz="0.307928"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45258 0.53086 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.45258 0.53086 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.37185" rpy="0 0 0"/><geometry><box size="0.45258 0.53086 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.37185" rpy="0 0 0"/><geometry><box size="0.45258 0.53086 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.25793 0.18967" rpy="0 0 0"/><geometry><box size="0.45258 0.01500 0.37935"/></geometry></visual>
    <collision><origin xyz="0.00000 0.25793 0.18967" rpy="0 0 0"/><geometry><box size="0.45258 0.01500 0.37935"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.25793 0.18967" rpy="0 0 0"/><geometry><box size="0.45258 0.01500 0.37935"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.25793 0.18967" rpy="0 0 0"/><geometry><box size="0.45258 0.01500 0.37935"/></geometry></collision>
    <visual><origin xyz="-0.21879 0.00000 0.18967" rpy="0 0 0"/><geometry><box size="0.01500 0.53086 0.37935"/></geometry></visual>
    <collision><origin xyz="-0.21879 0.00000 0.18967" rpy="0 0 0"/><geometry><box size="0.01500 0.53086 0.37935"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.14444" rpy="0 0 0"/><geometry><box size="0.45258 0.53086 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.14444" rpy="0 0 0"/><geometry><box size="0.45258 0.53086 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.21525 0.00000 -0.03153" rpy="0 0 0"/><mass value="4.09264"/><inertia ixx="0.097962" ixy="0" ixz="0" iyy="0.076120" iyz="0" izz="0.146549"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49686 0.20091"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49686 0.20091"/></geometry></collision>
    <visual><origin xyz="-0.22129 0.00000 -0.08495" rpy="0 0 0"/><geometry><box size="0.41258 0.49086 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.22129 0.00000 -0.08495" rpy="0 0 0"/><geometry><box size="0.41258 0.49086 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.22129 0.23793 0.00000" rpy="0 0 0"/><geometry><box size="0.41258 0.01500 0.18491"/></geometry></visual>
    <collision><origin xyz="-0.22129 0.23793 0.00000" rpy="0 0 0"/><geometry><box size="0.41258 0.01500 0.18491"/></geometry></collision>
    <visual><origin xyz="-0.22129 -0.23793 0.00000" rpy="0 0 0"/><geometry><box size="0.41258 0.01500 0.18491"/></geometry></visual>
    <collision><origin xyz="-0.22129 -0.23793 0.00000" rpy="0 0 0"/><geometry><box size="0.41258 0.01500 0.18491"/></geometry></collision>
    <visual><origin xyz="-0.42008 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49086 0.18491"/></geometry></visual>
    <collision><origin xyz="-0.42008 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.49086 0.18491"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03688 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03376"/><inertia ixx="0.000048" ixy="0" ixz="0" iyy="0.000008" iyz="0" izz="0.000054"/></inertial>
    <visual><origin xyz="0.04362 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01664 0.12895 0.01664"/></geometry></visual>
    <collision><origin xyz="0.04362 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01664 0.12895 0.01664"/></geometry></collision>
    <visual><origin xyz="0.01765 0.04783 0.00000" rpy="0 0 0"/><geometry><box size="0.03530 0.01331 0.01331"/></geometry></visual>
    <collision><origin xyz="0.01765 0.04783 0.00000" rpy="0 0 0"/><geometry><box size="0.03530 0.01331 0.01331"/></geometry></collision>
    <visual><origin xyz="0.01765 -0.04783 0.00000" rpy="0 0 0"/><geometry><box size="0.03530 0.01331 0.01331"/></geometry></visual>
    <collision><origin xyz="0.01765 -0.04783 0.00000" rpy="0 0 0"/><geometry><box size="0.03530 0.01331 0.01331"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.22629 0.00000 0.25439" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.35069" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.03190" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
