<?xml version="1.0"?>
<robot name="train_016">
  <link name="base">
    <inertial><origin xyz="-0.03073 0.00000 0.14764" rpy="0 0 0"/><mass value="6.69162"/><inertia ixx="0.236884" ixy="0" ixz="0" iyy="0.143116" iyz="0" izz="0.272794"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.40065 0.57330 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.40065 0.57330 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.30254" rpy="0 0 0"/><geometry><box size="0.40065 0.57330 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.30254" rpy="0 0 0"/><geometry><box size="0.40065 0.57330 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.27915 0.15502" rpy="0 0 0"/><geometry><box size="0.40065 0.01500 0.31004"/></geometry></visual>
    <collision><origin xyz="0.00000 0.27915 0.15502" rpy="0 0 0"/><geometry><box size="0.40065 0.01500 0.31004"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.27915 0.15502" rpy="0 0 0"/><geometry><box size="0.40065 0.01500 0.31004"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.27915 0.15502" rpy="0 0 0"/><geometry><box size="0.40065 0.01500 0.31004"/></geometry></collision>
    <visual><origin xyz="-0.19283 0.00000 0.15502" rpy="0 0 0"/><geometry><box size="0.01500 0.57330 0.31004"/></geometry></visual>
    <collision><origin xyz="-0.19283 0.00000 0.15502" rpy="0 0 0"/><geometry><box size="0.01500 0.57330 0.31004"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.11919" rpy="0 0 0"/><geometry><box size="0.40065 0.57330 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.11919" rpy="0 0 0"/><geometry><box size="0.40065 0.57330 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.18892 0.00000 -0.02668" rpy="0 0 0"/><mass value="3.40224"/><inertia ixx="0.089436" ixy="0" ixz="0" iyy="0.046984" iyz="0" izz="0.122470"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53930 0.15685"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53930 0.15685"/></geometry></collision>
    <visual><origin xyz="-0.19533 0.00000 -0.06292" rpy="0 0 0"/><geometry><box size="0.36065 0.53330 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.19533 0.00000 -0.06292" rpy="0 0 0"/><geometry><box size="0.36065 0.53330 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.19533 0.25915 0.00000" rpy="0 0 0"/><geometry><box size="0.36065 0.01500 0.14085"/></geometry></visual>
    <collision><origin xyz="-0.19533 0.25915 0.00000" rpy="0 0 0"/><geometry><box size="0.36065 0.01500 0.14085"/></geometry></collision>
    <visual><origin xyz="-0.19533 -0.25915 0.00000" rpy="0 0 0"/><geometry><box size="0.36065 0.01500 0.14085"/></geometry></visual>
    <collision><origin xyz="-0.19533 -0.25915 0.00000" rpy="0 0 0"/><geometry><box size="0.36065 0.01500 0.14085"/></geometry></collision>
    <visual><origin xyz="-0.36815 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53330 0.14085"/></geometry></visual>
    <collision><origin xyz="-0.36815 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.53330 0.14085"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04067 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03929"/><inertia ixx="0.000079" ixy="0" ixz="0" iyy="0.000011" iyz="0" izz="0.000088"/></inertial>
    <visual><origin xyz="0.04751 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01656 0.15447 0.01656"/></geometry></visual>
    <collision><origin xyz="0.04751 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01656 0.15447 0.01656"/></geometry></collision>
    <visual><origin xyz="0.01961 0.06067 0.00000" rpy="0 0 0"/><geometry><box size="0.03923 0.01325 0.01325"/></geometry></visual>
    <collision><origin xyz="0.01961 0.06067 0.00000" rpy="0 0 0"/><geometry><box size="0.03923 0.01325 0.01325"/></geometry></collision>
    <visual><origin xyz="0.01961 -0.06067 0.00000" rpy="0 0 0"/><geometry><box size="0.03923 0.01325 0.01325"/></geometry></visual>
    <collision><origin xyz="0.01961 -0.06067 0.00000" rpy="0 0 0"/><geometry><box size="0.03923 0.01325 0.01325"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.20033 0.00000 0.20712" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.30655" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 -0.02580" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
