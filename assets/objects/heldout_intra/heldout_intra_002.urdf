<?xml version="1.0"?>
<robot name="heldout_intra_002">
  <link name="base">
    <inertial><origin xyz="-0.04953 0.00000 0.30504" rpy="0 0 0"/><mass value="11.35469"/><inertia ixx="0.844688" ixy="0" ixz="0" iyy="0.625110" iyz="0" izz="0.578767"/></inertial>
    <visual><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43566 0.64951 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.00750" rpy="0 0 0"/><geometry><box size="0.43566 0.64951 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.67867" rpy="0 0 0"/><geometry><box size="0.43566 0.64951 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.67867" rpy="0 0 0"/><geometry><box size="0.43566 0.64951 0.01500"/></geometry></collision>
    <visual><origin xyz="0.00000 0.31725 0.34309" rpy="0 0 0"/><geometry><box size="0.43566 0.01500 0.68617"/></geometry></visual>
    <collision><origin xyz="0.00000 0.31725 0.34309" rpy="0 0 0"/><geometry><box size="0.43566 0.01500 0.68617"/></geometry></collision>
    <visual><origin xyz="0.00000 -0.31725 0.34309" rpy="0 0 0"/><geometry><box size="0.43566 0.01500 0.68617"/></geometry></visual>
    <collision><origin xyz="0.00000 -0.31725 0.34309" rpy="0 0 0"/><geometry><box size="0.43566 0.01500 0.68617"/></geometry></collision>
    <visual><origin xyz="-0.21033 0.00000 0.34309" rpy="0 0 0"/><geometry><box size="0.01500 0.64951 0.68617"/></geometry></visual>
    <collision><origin xyz="-0.21033 0.00000 0.34309" rpy="0 0 0"/><geometry><box size="0.01500 0.64951 0.68617"/></geometry></collision>
    <visual><origin xyz="0.00000 0.00000 0.08860" rpy="0 0 0"/><geometry><box size="0.43566 0.64951 0.01500"/></geometry></visual>
    <collision><origin xyz="0.00000 0.00000 0.08860" rpy="0 0 0"/><geometry><box size="0.43566 0.64951 0.01500"/></geometry></collision>
  </link>
  <link name="door_0">
    <inertial><origin xyz="0.00750 0.32275 0.29129" rpy="0 0 0"/><mass value="2.80104"/><inertia ixx="0.175397" ixy="0" ixz="0" iyy="0.078189" iyz="0" izz="0.097313"/></inertial>
    <visual><origin xyz="0.00750 0.32275 0.29129" rpy="0 0 0"/><geometry><box size="0.01500 0.64551 0.57857"/></geometry></visual>
    <collision><origin xyz="0.00750 0.32275 0.29129" rpy="0 0 0"/><geometry><box size="0.01500 0.64551 0.57857"/></geometry></collision>
  </link>
  <link name="handle_0">
    <inertial><origin xyz="0.04239 0.00000 0.00000" rpy="0 0 0"/><mass value="0.05384"/><inertia ixx="0.000100" ixy="0" ixz="0" iyy="0.000115" iyz="0" izz="0.000018"/></inertial>
    <visual><origin xyz="0.05013 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01962 0.01962 0.14820"/></geometry></visual>
    <collision><origin xyz="0.05013 0.00000 0.00000" rpy="0 0 0"/><geometry><box size="0.01962 0.01962 0.14820"/></geometry></collision>
    <visual><origin xyz="0.02016 0.00000 0.05448" rpy="0 0 0"/><geometry><box size="0.04032 0.01570 0.01570"/></geometry></visual>
    <collision><origin xyz="0.02016 0.00000 0.05448" rpy="0 0 0"/><geometry><box size="0.04032 0.01570 0.01570"/></geometry></collision>
    <visual><origin xyz="0.02016 0.00000 -0.05448" rpy="0 0 0"/><geometry><box size="0.04032 0.01570 0.01570"/></geometry></visual>
    <collision><origin xyz="0.02016 0.00000 -0.05448" rpy="0 0 0"/><geometry><box size="0.04032 0.01570 0.01570"/></geometry></collision>
  </link>
  <joint name="door_0_joint" type="revolute">
    <parent link="base"/><child link="door_0"/>
    <origin xyz="0.21783 -0.32475 0.08860" rpy="0 0 0"/><axis xyz="0.00000 0.00000 -1.00000"/>
    <limit lower="0.00000" upper="1.60000" effort="100" velocity="2"/>
    <dynamics damping="2.0" friction="0.0"/>
  </joint>
  <joint name="handle_0_fixed" type="fixed">
    <parent link="door_0"/><child link="handle_0"/>
    <origin xyz="0.01500 0.57125 0.28923" rpy="0 0 0"/><axis xyz="1.00000 0.00000 0.00000"/>
  </joint>
</robot>
