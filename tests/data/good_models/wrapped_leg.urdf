<?xml version="1.0"?>
<!-- A leg welded to the ground whose muscles wrap over every kind of wrap
     surface: a cylinder at the knee (quadrant +x), a sphere at the hip, an
     ellipsoid behind the knee, a cylinder on the thigh used by a muscle with
     no point on the thigh, and a muscle that wraps over two surfaces in a
     row. Used by the geometry, model and fitting tests. -->
<robot name="wrapped_leg" xmlns:predgait="https://predgait.org/model-format/1">
  <link name="ground"/>
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0.1 0"/>
      <mass value="10"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="ground_pelvis" type="fixed">
    <parent link="ground"/>
    <child link="pelvis"/>
    <origin xyz="0 1 0"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 -0.2 0"/>
      <mass value="7"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="hip" type="floating">
    <parent link="pelvis"/>
    <child link="thigh"/>
    <origin xyz="0 -0.07 0.08"/>
    <predgait:axis type="rotation" xyz="0 0 1" coordinate="hip_flexion"/>
    <predgait:axis type="rotation" xyz="1 0 0" coordinate="hip_adduction"/>
    <predgait:axis type="rotation" xyz="0 1 0" coordinate="hip_rotation"/>
  </joint>
  <link name="shank">
    <inertial>
      <origin xyz="0 -0.2 0"/>
      <mass value="3"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="knee" type="revolute">
    <parent link="thigh"/>
    <child link="shank"/>
    <origin xyz="0 -0.4 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="0.1" effort="0" velocity="0"/>
  </joint>
  <link name="foot">
    <inertial>
      <origin xyz="0.05 -0.03 0"/>
      <mass value="1"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="ankle" type="revolute">
    <parent link="shank"/>
    <child link="foot"/>
    <origin xyz="0 -0.4 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7" upper="0.5" effort="0" velocity="0"/>
  </joint>
  <predgait:coordinate name="hip_flexion" lower="-0.5" upper="1.5"/>
  <predgait:coordinate name="hip_adduction" lower="-0.4" upper="0.4"/>
  <predgait:coordinate name="hip_rotation" lower="-0.5" upper="0.5"/>

  <predgait:wrap name="knee_cylinder" link="thigh" type="cylinder" xyz="0 -0.4 0" radius="0.025" length="0.12" quadrant="+x"/>
  <predgait:wrap name="femoral_head" link="thigh" type="sphere" xyz="0 0 0" radius="0.035"/>
  <predgait:wrap name="condyles" link="thigh" type="ellipsoid" xyz="-0.015 -0.4 0" rpy="0 0 0.3" dimensions="0.03 0.022 0.04"/>
  <predgait:wrap name="hamstring_cylinder" link="thigh" type="cylinder" xyz="0 -0.4 0" radius="0.05" length="0.12" quadrant="-x"/>

  <predgait:muscle name="vasti" f_max="5000" l_opt="0.1" l_ts="0.15">
    <predgait:point link="thigh" xyz="0.035 -0.25 0.01"/>
    <predgait:point link="shank" xyz="0.04 -0.05 0"/>
    <predgait:path_wrap wrap="knee_cylinder"/>
  </predgait:muscle>
  <predgait:muscle name="gastrocnemius" f_max="3000" l_opt="0.06" l_ts="0.38">
    <predgait:point link="thigh" xyz="-0.02 -0.34 0.02"/>
    <predgait:point link="shank" xyz="-0.03 -0.25 0.01"/>
    <predgait:point link="foot" xyz="-0.05 0 0"/>
    <predgait:path_wrap wrap="condyles" range="1 2"/>
  </predgait:muscle>
  <predgait:muscle name="hamstrings" f_max="2500" l_opt="0.1" l_ts="0.33">
    <predgait:point link="pelvis" xyz="-0.06 -0.1 0.07"/>
    <predgait:point link="shank" xyz="0 -0.075 0"/>
    <predgait:path_wrap wrap="hamstring_cylinder" range="-1 -1"/>
  </predgait:muscle>
  <predgait:muscle name="rectus_femoris" f_max="1200" l_opt="0.08" l_ts="0.35">
    <predgait:point link="pelvis" xyz="0.03 -0.03 0.08"/>
    <predgait:point link="shank" xyz="0.04 -0.05 0.005"/>
    <predgait:path_wrap wrap="femoral_head"/>
    <predgait:path_wrap wrap="knee_cylinder"/>
  </predgait:muscle>
</robot>
