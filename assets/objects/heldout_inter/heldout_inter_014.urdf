<?xml version="1.0"?>
<robot name="heldout_inter_014">
  <link name="base">
    <inertial><origin xyz="-0.04094 0.00000 0.27765" rpy="0 0 0"/><mass value="11.94991"/><inertia ixx="0.801718" ixy="0" ixz="0" iyy="0.593344" iyz="0" izz="0.560523"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.63982" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.63982" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.30317 0.32366" rpy="0 0 0"/><geometry><box size="0.42049 0.01500 0.64732"/></geometry></visual>
    <collision><origin xyz="0.00000 0.30317 0.32366" rpy="0 0 0"/><geometry><box size="0.42049 0.01500 0.64732"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.30317 0.32366" rpy="0 0 0"/><geometry><box size="0.42049 0.01500 0.64732"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.30317 0.32366" rpy="0 0 0"/><geometry><box size="0.42049 0.01500 0.64732"/></geometry></collision>
    <visual><origin xyz="-0.20275 0.00000 0.32366" rpy="0 0 0"/><geometry><box size="0.01500 0.62134 0.64732"/></geometry></visual>
    <collision><origin xyz="-0.20275 0.00000 0.32366" rpy="0 0 0"/><geometry><box size="0.01500 0.62134 0.64732"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.06115" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.06115" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.23548" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.23548" rpy="0 0 0"/><geometry><box size="0.42049 0.62134 0.01500"/></geometry></collision>
  </link>
  <link name="drawer_0">
    <inertial><origin xyz="-0.19876 0.00000 -0.02753" rpy="0 0 0"/><mass value="3.74590"/><inertia ixx="0.115215" ixy="0" ixz="0" iyy="0.056358" iyz="0" izz="0.156510"/></inertial>
    <visual><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58734 0.15533"/></geometry></visual>
    <collision><origin xyz="-0.00750 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58734 0.15533"/></geometry></collision>
    <visual><origin xyz="-0.20525 0.00000 -0.06217" rpy="0 0 0"/><geometry><box size="0.38049 0.58134 0.01500"/></geometry></visual>
    <collision><origin xyz="-0.20525 0.00000 -0.06217" rpy="0 0 0"/><geometry><box size="0.38049 0.58134 0.01500"/></geometry></collision>
    <visual><origin xyz="-0.20525 0.28317 0.00000" rpy="0 0 0"/><geometry><box size="0.38049 0.01500 0.13933"/></geometry></visual>
    <collision><origin xyz="-0.20525 0.28317 0.00000" rpy="0 0 0"/><geometry><box size="0.38049 0.01500 0.13933"/></geometry></collision>
    <visual><origin xyz="-0.20525 -0.28317 0.00000" rpy="0 0 0"/><geometry><box size="0.38049 0.01500 0.13933"/></geometry></visual>
    <collision><origin xyz="-0.20525 -0.28317 0.00000" rpy="0 0 0"/><geometry><box size="0.38049 0.01500 0.13933"/></geometry></collision>
    <visual><origin xyz="-0.38799 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58134 0.13933"/></geometry></visual>
    <collision><origin xyz="-0.38799 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01500 0.58134 0.13933"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.03731 0.00000 0.00000" rpy="0 0 0"/><mass value="0.02464"/><inertia ixx="0.000014" ixy="0" ixz="0" iyy="0.000007" iyz="0" izz="0.000020"/></inertial>
    <visual><origin xyz="0.04819 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01628 0.08147 0.01628"/></geometry></visual>
    <collision><origin xyz="0.04819 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01628 0.08147 0.01628"/></geometry></collision>
    <visual><origin xyz="0.02003 0.02445 0.00000" rpy="0 0 0"/><geometry><box size="0.04005 0.01303 0.01303"/></geometry></visual>
    <collision><origin xyz="0.02003 0.02445 0.00000" rpy="0 0 0"/><geometry><box size="0.04005 0.01303 0.01303"/></geometry></collision>
    <visual><origin xyz="0.02003 -0.02445 0.00000" rpy="0 0 0"/><geometry><box size="0.04005 0.01303 0.01303"/></geometry></visual>
    <collision><origin xyz="0.02003 -0.02445 0.00000" rpy="0 0 0"/><geometry><box size="0.04005 0.01303 0.01303"/></geometry></collision>
  </link>
  <link name="door_1">
    <inertial><origin xyz="0.00750 -0.30867 0.19842" rpy="0 0 0"/><mass value="1.81884"/><inertia ixx="0.081155" ixy="0" ixz="0" iyy="0.023424" iyz="0" izz="0.057798"/></inertial>
    <visual><origin xyz="0.00750 -0.30867 0.19842" rpy="0 0 0"/><geometry><box size="0.01500 0.61734 0.39284"/></geometry></visual>
    <collision><origin xyz="0.00750 -0.30867 0.19842" rpy="0 0 0"/><geometry><box size="0.01500 0.61734 0.39284"/></geometry></collision>
  </link>
  <link name="handle_1">
    <inertial><origin xyz="0.04387 0.00000 0.00000" rpy="0 0 0"/><mass value="0.04778"/><inertia ixx="0.000067" ixy="0" ixz="0" iyy="0.000081" iyz="0" izz="0.000017"/></inertial>
    <visual><origin xyz="0.05350 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01926 0.01926 0.12782"/></geometry></visual>
    <collision><origin xyz="0.05350 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01926 0.01926 0.12782"/></geometry></collision>
    <visual><origin xyz="0.02194 0.00000 0.04465" rpy="0 0 0"/><geometry><box size="0.04387 0.01541 0.01541"/></geometry></visual>
    <collision><origin xyz="0.02194 0.00000 0.04465" rpy="0 0 0"/><geometry><box size="0.04387 0.01541 0.01541"/></geometry></collision>
    <visual><origin xyz="0.02194 0.00000 -0.04465" rpy="0 0 0"/><geometry><box size="0.04387 0.01541 0.01541"/></geometry></visual>
    <collision><origin xyz="0.02194 0.00000 -0.04465" rpy="0 0 0"/><geometry><box size="0.04387 0.01541 0.01541"/></geometry></collision>
  </link>
  <joint name="drawer_0_joint" type="prismatic">
    <parent link="base"/><child link="drawer_0"/>
    <origin xyz="0.21025 0.00000 0.14831" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
    <limit lower="0.00000" upper="0.32342" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="drawer_0"/><child link="handle_0"/>
    <origin xyz="0.00000 0.00000 0.00483" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
  <joint name="door_1_joint" type="revolute">
    <parent link="base"/><child link="door_1"/>
    <origin xyz="0.21025 0.31067 0.23548" rpy="0 0 0"/><axis xyz="0.00000 0.00000 1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_1_fixed" type="fixed">
    <parent link="door_1"/><child link="handle_1"/>
    <origin xyz="0.01500 -0.56100 0.19204" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
