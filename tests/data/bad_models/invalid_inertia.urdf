<?xml version="1.0"?>
<!-- bad model "invalid_inertia": the base model (../good_models/base.urdf) with one fault, on the line marked ERR. -->
<robot name="base" xmlns:predgait="https://predgait.org/model-format/1">
  <link name="ground"/>
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0.1 0" rpy="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="2" ixy="0" ixz="0" iyy="1" iyz="0" izz="2"/>
    </inertial>
  </link>
  <joint name="ground_pelvis" type="floating">
    <parent link="ground"/>
    <child link="pelvis"/>
    <predgait:axis type="translation" xyz="1 0 0" coordinate="pelvis_tx"/>
    <predgait:axis type="translation" xyz="0 1 0" coordinate="pelvis_ty"/>
    <predgait:axis type="rotation" xyz="0 0 1" coordinate="pelvis_tilt"/>
  </joint>
  <link name="thigh_r">
    <inertial>
      <origin xyz="0 -0.2 0"/>
      <mass value="7"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="hip_r" type="revolute">
    <parent link="pelvis"/>
    <child link="thigh_r"/>
    <origin xyz="0 -0.07 0.08"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" effort="0" velocity="0"/>
  </joint>
  <link name="shank_r">
    <inertial>
      <origin xyz="0 -0.2 0"/>
      <mass value="3"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="-0.005" iyz="0" izz="0.5"/> <!--ERR-->
    </inertial>
  </link>
  <joint name="knee_r" type="revolute">
    <parent link="thigh_r"/>
    <child link="shank_r"/>
    <origin xyz="0 -0.4 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="0.1" effort="0" velocity="0"/>
  </joint>
  <predgait:coordinate name="pelvis_tx" lower="-5" upper="5"/>
  <predgait:coordinate name="pelvis_ty" lower="0" upper="2" default="0.9"/>
  <predgait:coordinate name="pelvis_tilt" lower="-1.5" upper="1.5"/>
  <predgait:coordinate name="knee_r" damping="0.1" mirror="knee_r" mirror_sign="+1">
    <predgait:limit_torque lower_gain="11" lower_rate="11" upper_gain="6" upper_rate="34"/>
  </predgait:coordinate>
  <predgait:muscle name="vasti_r" f_max="5000" l_opt="0.11" l_ts="0.12">
    <predgait:point link="thigh_r" xyz="0.03 -0.2 0.03"/>
    <predgait:point link="shank_r" xyz="0.04 0.03 0"/>
  </predgait:muscle>
  <predgait:contact name="foot_r" link="shank_r" xyz="0 -0.45 0" radius="0.03" stiffness="1e6" dissipation="2"/>
  <predgait:motor name="hip_motor_r" coordinate="hip_r" optimal_torque="100"/>
</robot>
