<?xml version="1.0"?>
<robot name="train_020">
  <link name="base">
    <inertial><origin xyz="-0.03474 0.00000 0.34610" rpy="0 0 0"/><mass value="10.37522"/><inertia ixx="0.663646" ixy="0" ixz="0" iyy="0.580091" iyz="0" izz="0.306061"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.72888" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.72888" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.22984 0.36819" rpy="0 0 0"/><geometry><box size="0.35871 0.01500 0.73638"/></geometry></visual>
    <collision><origin xyz="0.00000 0.22984 0.36819" rpy="0 0 0"/><geometry><box size="0.35871 0.01500 0.73638"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.22984 0.36819" rpy="0 0 0"/><geometry><box size="0.35871 0.01500 0.73638"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.22984 0.36819" rpy="0 0 0"/><geometry><box size="0.35871 0.01500 0.73638"/></geometry></collision>
    <visual><origin xyz="-0.17186 0.00000 0.36819" rpy="0 0 0"/><geometry><box size="0.01500 0.47467 0.73638"/></geometry></visual>
    <collision><origin xyz="-0.17186 0.00000 0.36819" rpy="0 0 0"/><geometry><box size="0.01500 0.47467 0.73638"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.07942" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.07942" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.29341" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.29341" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.50739" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.50739" rpy="0 0 0"/><geometry><box size="0.35871 0.47467 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.16830 0.00000 -0.02728" rpy="0 0 0"/><mass value="3.12267"/><inertia ixx="0.060427" ixy="0" ixz="0" iyy="0.038873" iyz="0" izz="0.079513"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44067 0.19499"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44067 0.19499"/></geometry></collision>
    <visual><origin xyz="-0.17436 0.00000 -0.08199" rpy="0 0 0"/><geometry><box size="0.31871 0.43467 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17436 0.00000 -0.08199" rpy="0 0 0"/><geometry><box size="0.31871 0.43467 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17436 0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.17436 0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></collision>
    <visual><origin xyz="-0.17436 -0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.17436 -0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></collision>
    <visual><origin xyz="-0.32621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43467 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.32621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43467 0.17899"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03803 0.00000 0.00000" rpy="0 0 0"/><mass value="0.03708"/><inertia ixx="0.000064" ixy="0" ixz="0" iyy="0.000009" iyz="0" izz="0.000072"/></inertial>
    <visual><origin xyz="0.04448 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01673 0.14298 0.01673"/></geometry></visual>
    <collision><origin xyz="0.04448 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01673 0.14298 0.01673"/></geometry></collision>
    <visual><origin xyz="0.01806 0.05476 0.00000" rpy="0 0 0"/><geometry><box size="0.03612 0.01339 0.01339"/></geometry></visual>
    <collision><origin xyz="0.01806 0.05476 0.00000" rpy="0 0 0"/><geometry><box size="0.03612 0.01339 0.01339"/></geometry></collision>
    <visual><origin xyz="0.01806 -0.05476 0.00000" rpy="0 0 0"/><geometry><box size="0.03612 0.01339 0.01339"/></geometry></visual>
    <collision><origin xyz="0.01806 -0.05476 0.00000" rpy="0 0 0"/><geometry><box size="0.03612 0.01339 0.01339"/></geometry></collision>
  </link>
  <link name="drawer_1">
    <inertial><origin xyz="-0.16830 0.00000 -0.02728" rpy="0 0 0"/><mass value="3.12267"/><inertia ixx="0.060427" ixy="0" ixz="0" iyy="0.038873" iyz="0" izz="0.079513"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44067 0.19499"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44067 0.19499"/></geometry></collision>
    <visual><origin xyz="-0.17436 0.00000 -0.08199" rpy="0 0 0"/><geometry><box size="0.31871 0.43467 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17436 0.00000 -0.08199" rpy="0 0 0"/><geometry><box size="0.31871 0.43467 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17436 0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.17436 0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></collision>
    <visual><origin xyz="-0.17436 -0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.17436 -0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></collision>
    <visual><origin xyz="-0.32621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43467 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.32621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43467 0.17899"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.03717 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04276"/><inertia ixx="0.000063" ixy="0" ixz="0" iyy="0.000011" iyz="0" izz="0.000072"/></inertial>
    <visual><origin xyz="0.04385 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01863 0.13180 0.01863"/></geometry></visual>
    <collision><origin xyz="0.04385 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01863 0.13180 0.01863"/></geometry></collision>
    <visual><origin xyz="0.01727 0.04727 0.00000" rpy="0 0 0"/><geometry><box size="0.03453 0.01490 0.01490"/></geometry></visual>
    <collision><origin xyz="0.01727 0.04727 0.00000" rpy="0 0 0"/><geometry><box size="0.03453 0.01490 0.01490"/></geometry></collision>
    <visual><origin xyz="0.01727 -0.04727 0.00000" rpy="0 0 0"/><geometry><box size="0.03453 0.01490 0.01490"/></geometry></visual>
    <collision><origin xyz="0.01727 -0.04727 0.00000" rpy="0 0 0"/><geometry><box size="0.03453 0.01490 0.01490"/></geometry></collision>
  </link>
  <link name="drawer_2">
    <inertial><origin xyz="-0.16830 0.00000 -0.02728" rpy="0 0 0"/><mass value="3.12267"/><inertia ixx="0.060427" ixy="0" ixz="0" iyy="0.038873" iyz="0" izz="0.079513"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44067 0.19499"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.44067 0.19499"/></geometry></collision>
    <visual><origin xyz="-0.17436 0.00000 -0.08199" rpy="0 0 0"/><geometry><box size="0.31871 0.43467 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.17436 0.00000 -0.08199" rpy="0 0 0"/><geometry><box size="0.31871 0.43467 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.17436 0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.17436 0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></collision>
    <visual><origin xyz="-0.17436 -0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.17436 -0.20984 0.00000" rpy="0 0 0"/><geometry><box size="0.31871 0.01500 0.17899"/></geometry></collision>
    <visual><origin xyz="-0.32621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43467 0.17899"/></geometry></visual>
    <collision><origin xyz="-0.32621 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.43467 0.17899"/></geometry></collision>
  </link>
  <link name="handle_2">
    <inertial><origin xyz="0.04056 0.00000 0.00000" rpy="0 0 0"/><mass value="0.01897"/><inertia ixx="0.000017" ixy="0" ixz="0" iyy="0.000005" iyz="0" izz="0.000022"/></inertial>
    <visual><origin xyz="0.05084 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01308 0.10162 0.01308"/></geometry></visual>
    <collision><origin xyz="0.05084 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01308 0.10162 0.01308"/></geometry></collision>
    <visual><origin xyz="0.02215 0.03773 0.00000" rpy="0 0 0"/><geometry><box size="0.04430 0.01047 0.01047"/></geometry></visual>
    <collision><origin xyz="0.02215 0.03773 0.00000" rpy="0 0 0"/><geometry><box size="0.04430 0.01047 0.01047"/></geometry></collision>
    <visual><origin xyz="0.02215 -0.03773 0.00000" rpy="0 0 0"/><geometry><box size="0.04430 0.01047 0.01047"/></geometry></visual>
    <collision><origin xyz="0.02215 -0.03773 0.00000" rpy="0 0 0"/><geometry><box size="0.04430 0.01047 0.01047"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.17936 0.00000 0.18641" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27091" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.00504" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_1_joint" type="prismatic">
    <parent link="base"/><child link="drawer_1"/>
    <origin xyz="0.17936 0.00000 0.40040" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27091" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="drawer_1"/><child link="handle_1"/>
    <origin xyz="0.00000 0.00000 -0.03170" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="drawer_2_joint" type="prismatic">
    <parent link="base"/><child link="drawer_2"/>
    <origin xyz="0.17936 0.00000 0.61439" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.27091" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_2_fixed" type="fixed">
    <parent link="drawer_2"/><child link="handle_2"/>
    <origin xyz="0.00000 0.00000 -0.00010" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
