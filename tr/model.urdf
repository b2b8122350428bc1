<?xml version="1.0"?>
<!-- predgait model file, written by predgait from /work/main/models/tinamou/tinamou.urdf (format: docs/model-format.md) -->
<robot name="tinamou" xmlns:predgait="https://predgait.org/model-format/1">
    <predgait:gravity xyz="0 -9.80665 0"/>
    <predgait:ground_plane height="0"/>
    <link name="ground"/>
    <link name="pelvis">
        <inertial>
            <origin xyz="0.0382731 -0.01 0" rpy="0 0 0"/>
            <mass value="0.426735"/>
            <inertia ixx="0.0003779945" ixy="-0.0001720887" ixz="0" iyy="0.0009346263" iyz="0" izz="0.001036069"/>
        </inertial>
    </link>
    <link name="femur_r">
        <inertial>
            <origin xyz="0 -0.02394 0" rpy="0 0 0"/>
            <mass value="0.033245"/>
            <inertia ixx="8.46822e-06" ixy="0" ixz="0" iyy="2.765133e-06" iyz="0" izz="8.46822e-06"/>
        </inertial>
    </link>
    <link name="tibiotarsus_r">
        <inertial>
            <origin xyz="0 -0.03135 0" rpy="0 0 0"/>
            <mass value="0.01853"/>
            <inertia ixx="1.21913e-05" ixy="0" ixz="0" iyy="1.354589e-06" iyz="0" izz="1.21913e-05"/>
        </inertial>
    </link>
    <link name="tarsometatarsus_r">
        <inertial>
            <origin xyz="0 -0.02475 0" rpy="0 0 0"/>
            <mass value="0.004905"/>
            <inertia ixx="1.247844e-06" ixy="0" ixz="0" iyy="5.341545e-08" iyz="0" izz="1.247844e-06"/>
        </inertial>
    </link>
    <link name="digits_r">
        <inertial>
            <origin xyz="0.0144 -0.002 0" rpy="0 0 0"/>
            <mass value="0.0024525"/>
            <inertia ixx="3.17844e-08" ixy="0" ixz="0" iyy="2.673068e-07" iyz="0" izz="2.673068e-07"/>
        </inertial>
    </link>
    <link name="femur_l">
        <inertial>
            <origin xyz="0 -0.02394 0" rpy="0 0 0"/>
            <mass value="0.033245"/>
            <inertia ixx="8.46822e-06" ixy="0" ixz="0" iyy="2.765133e-06" iyz="0" izz="8.46822e-06"/>
        </inertial>
    </link>
    <link name="tibiotarsus_l">
        <inertial>
            <origin xyz="0 -0.03135 0" rpy="0 0 0"/>
            <mass value="0.01853"/>
            <inertia ixx="1.21913e-05" ixy="0" ixz="0" iyy="1.354589e-06" iyz="0" izz="1.21913e-05"/>
        </inertial>
    </link>
    <link name="tarsometatarsus_l">
        <inertial>
            <origin xyz="0 -0.02475 0" rpy="0 0 0"/>
            <mass value="0.004905"/>
            <inertia ixx="1.247844e-06" ixy="0" ixz="0" iyy="5.341545e-08" iyz="0" izz="1.247844e-06"/>
        </inertial>
    </link>
    <link name="digits_l">
        <inertial>
            <origin xyz="0.0144 -0.002 0" rpy="0 0 0"/>
            <mass value="0.0024525"/>
            <inertia ixx="3.17844e-08" ixy="0" ixz="0" iyy="2.673068e-07" iyz="0" izz="2.673068e-07"/>
        </inertial>
    </link>
    <joint name="ground_pelvis" type="floating">
        <parent link="ground"/>
        <child link="pelvis"/>
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <predgait:axis type="translation" xyz="1 0 0" coordinate="pelvis_tx"/>
        <predgait:axis type="translation" xyz="0 1 0" coordinate="pelvis_ty"/>
        <predgait:axis type="translation" xyz="0 0 1" coordinate="pelvis_tz"/>
        <predgait:axis type="rotation" xyz="0 0 1" coordinate="pelvis_tilt"/>
        <predgait:axis type="rotation" xyz="1 0 0" coordinate="pelvis_list"/>
        <predgait:axis type="rotation" xyz="0 1 0" coordinate="pelvis_rotation"/>
    </joint>
    <joint name="hip_r" type="floating">
        <parent link="pelvis"/>
        <child link="femur_r"/>
        <origin xyz="0 0 0.018" rpy="0 0 0.9599311"/>
        <predgait:axis type="rotation" xyz="0 0 1" coordinate="hip_flexion_r"/>
        <predgait:axis type="rotation" xyz="1 0 0" coordinate="hip_adduction_r"/>
        <predgait:axis type="rotation" xyz="0 1 0" coordinate="hip_rotation_r"/>
    </joint>
    <joint name="knee_angle_r" type="revolute">
        <parent link="femur_r"/>
        <child link="tibiotarsus_r"/>
        <origin xyz="0 -0.057 0" rpy="0 0 -1.5707959999999999"/>
        <axis xyz="0 0 1"/>
        <limit lower="-0.8726646" upper="1.047198" effort="0" velocity="0"/>
    </joint>
    <joint name="ankle_angle_r" type="revolute">
        <parent link="tibiotarsus_r"/>
        <child link="tarsometatarsus_r"/>
        <origin xyz="0 -0.095 0" rpy="0 0 1.1344640000000001"/>
        <axis xyz="0 0 1"/>
        <limit lower="-1.047198" upper="1.22173" effort="0" velocity="0"/>
    </joint>
    <joint name="mtp_angle_r" type="revolute">
        <parent link="tarsometatarsus_r"/>
        <child link="digits_r"/>
        <origin xyz="0 -0.055 0" rpy="0 0 -0.5235988"/>
        <axis xyz="0 0 1"/>
        <limit lower="-1.396263" upper="1.047198" effort="0" velocity="0"/>
    </joint>
    <joint name="hip_l" type="floating">
        <parent link="pelvis"/>
        <child link="femur_l"/>
        <origin xyz="0 0 -0.018" rpy="0 0 0.9599311"/>
        <predgait:axis type="rotation" xyz="0 0 1" coordinate="hip_flexion_l"/>
        <predgait:axis type="rotation" xyz="-1 0 0" coordinate="hip_adduction_l"/>
        <predgait:axis type="rotation" xyz="0 -1 0" coordinate="hip_rotation_l"/>
    </joint>
    <joint name="knee_angle_l" type="revolute">
        <parent link="femur_l"/>
        <child link="tibiotarsus_l"/>
        <origin xyz="0 -0.057 0" rpy="0 0 -1.5707959999999999"/>
        <axis xyz="0 0 1"/>
        <limit lower="-0.8726646" upper="1.047198" effort="0" velocity="0"/>
    </joint>
    <joint name="ankle_angle_l" type="revolute">
        <parent link="tibiotarsus_l"/>
        <child link="tarsometatarsus_l"/>
        <origin xyz="0 -0.095 0" rpy="0 0 1.1344640000000001"/>
        <axis xyz="0 0 1"/>
        <limit lower="-1.047198" upper="1.22173" effort="0" velocity="0"/>
    </joint>
    <joint name="mtp_angle_l" type="revolute">
        <parent link="tarsometatarsus_l"/>
        <child link="digits_l"/>
        <origin xyz="0 -0.055 0" rpy="0 0 -0.5235988"/>
        <axis xyz="0 0 1"/>
        <limit lower="-1.396263" upper="1.047198" effort="0" velocity="0"/>
    </joint>
    <predgait:coordinate name="pelvis_tx" lower="-5" upper="5" default="0" damping="0"/>
    <predgait:coordinate name="pelvis_ty" lower="0.05" upper="0.35" default="0.1651447" damping="0"/>
    <predgait:coordinate name="pelvis_tz" lower="-0.2" upper="0.2" default="0" damping="0"/>
    <predgait:coordinate name="pelvis_tilt" lower="-1.570796" upper="1.570796" default="0" damping="0"/>
    <predgait:coordinate name="pelvis_list" lower="-1.570796" upper="1.570796" default="0" damping="0"/>
    <predgait:coordinate name="pelvis_rotation" lower="-1.570796" upper="1.570796" default="0" damping="0"/>
    <predgait:coordinate name="hip_flexion_r" lower="-1.134464" upper="0.8726646" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.9337511" upper_angle="0.6719518" lower_gain="0.002216338" lower_rate="21.88" upper_gain="0.003581367" upper_rate="5.05"/>
    </predgait:coordinate>
    <predgait:coordinate name="hip_adduction_r" lower="-0.5235988" upper="0.3490659" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.4363323" upper_angle="0.2617994" lower_gain="4.40332e-05" lower_rate="14.94" upper_gain="4.40332e-05" upper_rate="14.94"/>
    </predgait:coordinate>
    <predgait:coordinate name="hip_rotation_r" lower="-0.6981317" upper="0.6981317" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.5585054" upper_angle="0.5585054" lower_gain="4.40332e-05" lower_rate="14.94" upper_gain="4.40332e-05" upper_rate="14.94"/>
    </predgait:coordinate>
    <predgait:coordinate name="knee_angle_r" lower="-0.8726646" upper="1.047198" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.6806784" upper_angle="0.8552113" lower_gain="0.01618954" lower_rate="11.33" upper_gain="0.00893874" upper_rate="33.94"/>
    </predgait:coordinate>
    <predgait:coordinate name="ankle_angle_r" lower="-1.047198" upper="1.22173" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.8203047" upper_angle="0.9948377" lower_gain="0.0002641992" lower_rate="12.12" upper_gain="0.00297958" upper_rate="38.11"/>
    </predgait:coordinate>
    <predgait:coordinate name="mtp_angle_r" lower="-1.396263" upper="1.047198" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-1.151917" upper_angle="0.8028515" lower_gain="0.0002641992" lower_rate="70.08" upper_gain="0.001320996" upper_rate="14.87"/>
    </predgait:coordinate>
    <predgait:coordinate name="hip_flexion_l" lower="-1.134464" upper="0.8726646" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.9337511" upper_angle="0.6719518" lower_gain="0.002216338" lower_rate="21.88" upper_gain="0.003581367" upper_rate="5.05"/>
    </predgait:coordinate>
    <predgait:coordinate name="hip_adduction_l" lower="-0.5235988" upper="0.3490659" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.4363323" upper_angle="0.2617994" lower_gain="4.40332e-05" lower_rate="14.94" upper_gain="4.40332e-05" upper_rate="14.94"/>
    </predgait:coordinate>
    <predgait:coordinate name="hip_rotation_l" lower="-0.6981317" upper="0.6981317" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.5585054" upper_angle="0.5585054" lower_gain="4.40332e-05" lower_rate="14.94" upper_gain="4.40332e-05" upper_rate="14.94"/>
    </predgait:coordinate>
    <predgait:coordinate name="knee_angle_l" lower="-0.8726646" upper="1.047198" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.6806784" upper_angle="0.8552113" lower_gain="0.01618954" lower_rate="11.33" upper_gain="0.00893874" upper_rate="33.94"/>
    </predgait:coordinate>
    <predgait:coordinate name="ankle_angle_l" lower="-1.047198" upper="1.22173" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-0.8203047" upper_angle="0.9948377" lower_gain="0.0002641992" lower_rate="12.12" upper_gain="0.00297958" upper_rate="38.11"/>
    </predgait:coordinate>
    <predgait:coordinate name="mtp_angle_l" lower="-1.396263" upper="1.047198" default="0" damping="6.372932e-05">
        <predgait:limit_torque lower_angle="-1.151917" upper_angle="0.8028515" lower_gain="0.0002641992" lower_rate="70.08" upper_gain="0.001320996" upper_rate="14.87"/>
    </predgait:coordinate>
    <predgait:muscle name="IC_r" f_max="13.79505" l_opt="0.05882901" l_ts="0.01960967" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.02676586 0.02096637 0.008"/>
        <predgait:point link="femur_r" xyz="0.008 -0.03 -0.002"/>
        <predgait:point link="femur_r" xyz="0.0065 -0.045 -0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 -0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="0.006 -0.007 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ILPR_r" f_max="5.476953" l_opt="0.05243646" l_ts="0.02823502" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.02085702 0.01992448 0.023"/>
        <predgait:point link="femur_r" xyz="0.006 -0.028 0.01"/>
        <predgait:point link="femur_r" xyz="0.0065 -0.045 0.005"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="0.007 -0.008 0.002"/>
    </predgait:muscle>
    <predgait:muscle name="ILPO_r" f_max="22.24981" l_opt="0.06205264" l_ts="0.04160456" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.02820972 0.01025726 0.021"/>
        <predgait:point link="femur_r" xyz="-0.006 -0.008 0.01"/>
        <predgait:point link="femur_r" xyz="0.003 -0.042 0.008"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="0.007 -0.008 0.002"/>
    </predgait:muscle>
    <predgait:muscle name="AMB_r" f_max="5.080882" l_opt="0.02179702" l_ts="0.04056312" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01268593 -0.002840261 0.014"/>
        <predgait:point link="femur_r" xyz="0.005 -0.025 -0.005"/>
        <predgait:point link="femur_r" xyz="0.0065 -0.045 -0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 0"/>
        <predgait:point link="tibiotarsus_r" xyz="0.006 -0.008 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ILFB_r" f_max="22.97974" l_opt="0.04567164" l_ts="0.04584544" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.03411857 0.009215375 0.02"/>
        <predgait:point link="femur_r" xyz="-0.01 -0.015 0.009"/>
        <predgait:point link="femur_r" xyz="-0.006 -0.04 0.008"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.004 -0.018 0.005"/>
    </predgait:muscle>
    <predgait:muscle name="FCLP_r" f_max="16.21675" l_opt="0.06201785" l_ts="0.03339423" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.05028228 -0.002773562 0.016"/>
        <predgait:point link="femur_r" xyz="-0.01 -0.03 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.006 -0.018 -0.003"/>
    </predgait:muscle>
    <predgait:muscle name="FCM_r" f_max="1.757019" l_opt="0.05631258" l_ts="0.03032216" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.04425927 -0.01389666 0.012"/>
        <predgait:point link="femur_r" xyz="-0.009 -0.03 -0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.005 -0.016 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="FMTL_r" f_max="32.08735" l_opt="0.01736371" l_ts="0.04156249" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="0.003 -0.015 0.005"/>
        <predgait:point link="femur_r" xyz="0.0065 -0.045 0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="0.007 -0.008 0.001"/>
    </predgait:muscle>
    <predgait:muscle name="FMTI_r" f_max="23.77794" l_opt="0.0181888" l_ts="0.04353744" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="0.004 -0.012 0"/>
        <predgait:point link="femur_r" xyz="0.0065 -0.045 0"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 0"/>
        <predgait:point link="tibiotarsus_r" xyz="0.007 -0.008 0"/>
    </predgait:muscle>
    <predgait:muscle name="FMTM_r" f_max="10.71306" l_opt="0.01576466" l_ts="0.03773494" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="0.002 -0.02 -0.004"/>
        <predgait:point link="femur_r" xyz="0.006 -0.045 -0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="0 0.0065 -0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="0.006 -0.008 -0.003"/>
    </predgait:muscle>
    <predgait:muscle name="FCLA_r" f_max="11.15631" l_opt="0.01871103" l_ts="0.008303275" alpha_opt="0.1745329" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.006 -0.03 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.006 -0.018 -0.003"/>
    </predgait:muscle>
    <predgait:muscle name="ITCa_r" f_max="19.72753" l_opt="0.01676901" l_ts="0.0177803" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.03244157 0.01181288 0.013"/>
        <predgait:point link="femur_r" xyz="0.003 -0.001 0.006"/>
    </predgait:muscle>
    <predgait:muscle name="ITCp_r" f_max="23.84005" l_opt="0.01139315" l_ts="0.01208024" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01778603 0.01430585 0.015"/>
        <predgait:point link="femur_r" xyz="0.002 0 0.006"/>
    </predgait:muscle>
    <predgait:muscle name="ITCr_r" f_max="15.01887" l_opt="0.01153514" l_ts="0.00808314" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.02218672 0.0008658366 0.013"/>
        <predgait:point link="femur_r" xyz="0.004 -0.004 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ITM_r" f_max="2.479292" l_opt="0.01068362" l_ts="0.003925243" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01540963 0.004747986 0.015"/>
        <predgait:point link="femur_r" xyz="0.003 -0.005 0.005"/>
    </predgait:muscle>
    <predgait:muscle name="IFE_r" f_max="6.708031" l_opt="0.01088071" l_ts="0.007419107" alpha_opt="0.1745329" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.0008087553 0.01610422 0.015"/>
        <predgait:point link="femur_r" xyz="0 0 0.006"/>
    </predgait:muscle>
    <predgait:muscle name="IFI_r" f_max="2.394738" l_opt="0.01541547" l_ts="0.003912529" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01193186 -0.01008121 0.012"/>
        <predgait:point link="femur_r" xyz="0.001 -0.034 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ISF_r" f_max="8.643949" l_opt="0.01656389" l_ts="0.01712829" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.03081926 -0.009495973 0.014"/>
        <predgait:point link="femur_r" xyz="-0.003 -0.004 0.005"/>
    </predgait:muscle>
    <predgait:muscle name="OM_r" f_max="16.19533" l_opt="0.01466142" l_ts="0.02336578" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.02977737 -0.01540482 0.006"/>
        <predgait:point link="pelvis" xyz="-0.007010221 -0.006313224 0.016"/>
        <predgait:point link="femur_r" xyz="-0.002 0 0.005"/>
    </predgait:muscle>
    <predgait:muscle name="PIFML_r" f_max="16.10967" l_opt="0.02394476" l_ts="0.01632695" alpha_opt="0.1745329" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.02693951 -0.01998156 0.011"/>
        <predgait:point link="femur_r" xyz="-0.004 -0.02 -0.001"/>
    </predgait:muscle>
    <predgait:muscle name="CFC_r" f_max="1.6678" l_opt="0.05154835" l_ts="0.02209215" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.0660392 -0.005551933 0.006"/>
        <predgait:point link="femur_r" xyz="-0.004 -0.012 0.001"/>
    </predgait:muscle>
    <predgait:muscle name="CFP_r" f_max="4.498905" l_opt="0.03241195" l_ts="0.02173131" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.04564845 -0.006018201 0.013"/>
        <predgait:point link="femur_r" xyz="-0.004 -0.014 0.001"/>
    </predgait:muscle>
    <predgait:muscle name="GL_r" f_max="50.04287" l_opt="0.01408186" l_ts="0.09526552" alpha_opt="0.3839724" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 0.006"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="GIM_r" f_max="8.381923" l_opt="0.01620233" l_ts="0.09279032" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 -0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 0"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 0"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="TCf_r" f_max="10.76233" l_opt="0.0152991" l_ts="0.08721622" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="0.003 -0.054 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="0.005 -0.02 0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="0.005 -0.082 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="0.004 -0.012 0"/>
    </predgait:muscle>
    <predgait:muscle name="GM_r" f_max="58.66462" l_opt="0.01275025" l_ts="0.08625702" alpha_opt="0.3839724" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_r" xyz="-0.004 -0.008 -0.005"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 -0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 -0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="TCt_r" f_max="21.91231" l_opt="0.01747874" l_ts="0.07051053" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_r" xyz="0.006 -0.01 0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="0.005 -0.082 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="0.004 -0.012 0"/>
    </predgait:muscle>
    <predgait:muscle name="FB_r" f_max="4.968463" l_opt="0.01325593" l_ts="0.05347541" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_r" xyz="0 -0.04 0.005"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0.005"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="FL_r" f_max="31.91564" l_opt="0.01680249" l_ts="0.1522357" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_r" xyz="0.004 -0.008 0.005"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.004 -0.06 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0.003"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0.002"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 0.001"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_r" xyz="0.012 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="FDL_r" f_max="16.31765" l_opt="0.01337834" l_ts="0.1551044" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_r" xyz="-0.003 -0.02 0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 0"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_r" xyz="0.024 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="EDL_r" f_max="10.74589" l_opt="0.01331852" l_ts="0.1206698" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_r" xyz="0.004 -0.015 0"/>
        <predgait:point link="tibiotarsus_r" xyz="0.005 -0.082 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="0.004 -0.014 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="0.003 -0.05 0"/>
        <predgait:point link="digits_r" xyz="0.012 0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="FPP2_r" f_max="10.25459" l_opt="0.01270749" l_ts="0.1700186" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 -0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 -0.001"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 -0.002"/>
        <predgait:point link="digits_r" xyz="0.016 -0.005 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="FPP3_r" f_max="14.38837" l_opt="0.012838" l_ts="0.1717648" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 0"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_r" xyz="0.018 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="FP2_r" f_max="3.871469" l_opt="0.01405354" l_ts="0.1629324" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 -0.002"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 -0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 -0.001"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 -0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 -0.001"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 -0.002"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 -0.003"/>
        <predgait:point link="digits_r" xyz="0.01 -0.005 -0.005"/>
    </predgait:muscle>
    <predgait:muscle name="FP3_r" f_max="13.23285" l_opt="0.01418747" l_ts="0.1644852" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 0"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 0"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 0"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 0"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_r" xyz="0.012 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="FP4_r" f_max="14.33901" l_opt="0.0140533" l_ts="0.1629297" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_r" xyz="-0.001 -0.051 0.004"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.001 -0.006 0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.007 -0.03 0.003"/>
        <predgait:point link="tibiotarsus_r" xyz="-0.0075 -0.093 0.002"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.0075 -0.003 0.002"/>
        <predgait:point link="tarsometatarsus_r" xyz="-0.006 -0.049 0.002"/>
        <predgait:point link="digits_r" xyz="-6e-04 -0.0065 0.003"/>
        <predgait:point link="digits_r" xyz="0.01 -0.005 0.005"/>
    </predgait:muscle>
    <predgait:muscle name="IC_l" f_max="13.79505" l_opt="0.05882901" l_ts="0.01960967" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.02676586 0.02096637 -0.008"/>
        <predgait:point link="femur_l" xyz="0.008 -0.03 0.002"/>
        <predgait:point link="femur_l" xyz="0.0065 -0.045 0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="0.006 -0.007 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ILPR_l" f_max="5.476953" l_opt="0.05243646" l_ts="0.02823502" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.02085702 0.01992448 -0.023"/>
        <predgait:point link="femur_l" xyz="0.006 -0.028 -0.01"/>
        <predgait:point link="femur_l" xyz="0.0065 -0.045 -0.005"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 -0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="0.007 -0.008 -0.002"/>
    </predgait:muscle>
    <predgait:muscle name="ILPO_l" f_max="22.24981" l_opt="0.06205264" l_ts="0.04160456" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.02820972 0.01025726 -0.021"/>
        <predgait:point link="femur_l" xyz="-0.006 -0.008 -0.01"/>
        <predgait:point link="femur_l" xyz="0.003 -0.042 -0.008"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 -0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="0.007 -0.008 -0.002"/>
    </predgait:muscle>
    <predgait:muscle name="AMB_l" f_max="5.080882" l_opt="0.02179702" l_ts="0.04056312" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01268593 -0.002840261 -0.014"/>
        <predgait:point link="femur_l" xyz="0.005 -0.025 0.005"/>
        <predgait:point link="femur_l" xyz="0.0065 -0.045 0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 0"/>
        <predgait:point link="tibiotarsus_l" xyz="0.006 -0.008 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ILFB_l" f_max="22.97974" l_opt="0.04567164" l_ts="0.04584544" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.03411857 0.009215375 -0.02"/>
        <predgait:point link="femur_l" xyz="-0.01 -0.015 -0.009"/>
        <predgait:point link="femur_l" xyz="-0.006 -0.04 -0.008"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.004 -0.018 -0.005"/>
    </predgait:muscle>
    <predgait:muscle name="FCLP_l" f_max="16.21675" l_opt="0.06201785" l_ts="0.03339423" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.05028228 -0.002773562 -0.016"/>
        <predgait:point link="femur_l" xyz="-0.01 -0.03 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.006 -0.018 0.003"/>
    </predgait:muscle>
    <predgait:muscle name="FCM_l" f_max="1.757019" l_opt="0.05631258" l_ts="0.03032216" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.04425927 -0.01389666 -0.012"/>
        <predgait:point link="femur_l" xyz="-0.009 -0.03 0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.005 -0.016 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="FMTL_l" f_max="32.08735" l_opt="0.01736371" l_ts="0.04156249" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="0.003 -0.015 -0.005"/>
        <predgait:point link="femur_l" xyz="0.0065 -0.045 -0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 -0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="0.007 -0.008 -0.001"/>
    </predgait:muscle>
    <predgait:muscle name="FMTI_l" f_max="23.77794" l_opt="0.0181888" l_ts="0.04353744" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="0.004 -0.012 0"/>
        <predgait:point link="femur_l" xyz="0.0065 -0.045 0"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 0"/>
        <predgait:point link="tibiotarsus_l" xyz="0.007 -0.008 0"/>
    </predgait:muscle>
    <predgait:muscle name="FMTM_l" f_max="10.71306" l_opt="0.01576466" l_ts="0.03773494" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="0.002 -0.02 0.004"/>
        <predgait:point link="femur_l" xyz="0.006 -0.045 0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="0 0.0065 0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="0.006 -0.008 0.003"/>
    </predgait:muscle>
    <predgait:muscle name="FCLA_l" f_max="11.15631" l_opt="0.01871103" l_ts="0.008303275" alpha_opt="0.1745329" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.006 -0.03 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.006 -0.018 0.003"/>
    </predgait:muscle>
    <predgait:muscle name="ITCa_l" f_max="19.72753" l_opt="0.01676901" l_ts="0.0177803" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.03244157 0.01181288 -0.013"/>
        <predgait:point link="femur_l" xyz="0.003 -0.001 -0.006"/>
    </predgait:muscle>
    <predgait:muscle name="ITCp_l" f_max="23.84005" l_opt="0.01139315" l_ts="0.01208024" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01778603 0.01430585 -0.015"/>
        <predgait:point link="femur_l" xyz="0.002 0 -0.006"/>
    </predgait:muscle>
    <predgait:muscle name="ITCr_l" f_max="15.01887" l_opt="0.01153514" l_ts="0.00808314" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.02218672 0.0008658366 -0.013"/>
        <predgait:point link="femur_l" xyz="0.004 -0.004 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ITM_l" f_max="2.479292" l_opt="0.01068362" l_ts="0.003925243" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01540963 0.004747986 -0.015"/>
        <predgait:point link="femur_l" xyz="0.003 -0.005 -0.005"/>
    </predgait:muscle>
    <predgait:muscle name="IFE_l" f_max="6.708031" l_opt="0.01088071" l_ts="0.007419107" alpha_opt="0.1745329" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.0008087553 0.01610422 -0.015"/>
        <predgait:point link="femur_l" xyz="0 0 -0.006"/>
    </predgait:muscle>
    <predgait:muscle name="IFI_l" f_max="2.394738" l_opt="0.01541547" l_ts="0.003912529" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="0.01193186 -0.01008121 -0.012"/>
        <predgait:point link="femur_l" xyz="0.001 -0.034 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="ISF_l" f_max="8.643949" l_opt="0.01656389" l_ts="0.01712829" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.03081926 -0.009495973 -0.014"/>
        <predgait:point link="femur_l" xyz="-0.003 -0.004 -0.005"/>
    </predgait:muscle>
    <predgait:muscle name="OM_l" f_max="16.19533" l_opt="0.01466142" l_ts="0.02336578" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.02977737 -0.01540482 -0.006"/>
        <predgait:point link="pelvis" xyz="-0.007010221 -0.006313224 -0.016"/>
        <predgait:point link="femur_l" xyz="-0.002 0 -0.005"/>
    </predgait:muscle>
    <predgait:muscle name="PIFML_l" f_max="16.10967" l_opt="0.02394476" l_ts="0.01632695" alpha_opt="0.1745329" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.02693951 -0.01998156 -0.011"/>
        <predgait:point link="femur_l" xyz="-0.004 -0.02 0.001"/>
    </predgait:muscle>
    <predgait:muscle name="CFC_l" f_max="1.6678" l_opt="0.05154835" l_ts="0.02209215" alpha_opt="0" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.0660392 -0.005551933 -0.006"/>
        <predgait:point link="femur_l" xyz="-0.004 -0.012 -0.001"/>
    </predgait:muscle>
    <predgait:muscle name="CFP_l" f_max="4.498905" l_opt="0.03241195" l_ts="0.02173131" alpha_opt="0.08726646" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="pelvis" xyz="-0.04564845 -0.006018201 -0.013"/>
        <predgait:point link="femur_l" xyz="-0.004 -0.014 -0.001"/>
    </predgait:muscle>
    <predgait:muscle name="GL_l" f_max="50.04287" l_opt="0.01408186" l_ts="0.09526552" alpha_opt="0.3839724" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 -0.006"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 -0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="GIM_l" f_max="8.381923" l_opt="0.01620233" l_ts="0.09279032" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 0"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 0"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="TCf_l" f_max="10.76233" l_opt="0.0152991" l_ts="0.08721622" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="0.003 -0.054 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="0.005 -0.02 -0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="0.005 -0.082 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="0.004 -0.012 0"/>
    </predgait:muscle>
    <predgait:muscle name="GM_l" f_max="58.66462" l_opt="0.01275025" l_ts="0.08625702" alpha_opt="0.3839724" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_l" xyz="-0.004 -0.008 0.005"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="TCt_l" f_max="21.91231" l_opt="0.01747874" l_ts="0.07051053" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_l" xyz="0.006 -0.01 -0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="0.005 -0.082 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="0.004 -0.012 0"/>
    </predgait:muscle>
    <predgait:muscle name="FB_l" f_max="4.968463" l_opt="0.01325593" l_ts="0.05347541" alpha_opt="0.2617994" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_l" xyz="0 -0.04 -0.005"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 -0.005"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 -0.004"/>
    </predgait:muscle>
    <predgait:muscle name="FL_l" f_max="31.91564" l_opt="0.01680249" l_ts="0.1522357" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_l" xyz="0.004 -0.008 -0.005"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.004 -0.06 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 -0.003"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 -0.002"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 -0.001"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_l" xyz="0.012 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="FDL_l" f_max="16.31765" l_opt="0.01337834" l_ts="0.1551044" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_l" xyz="-0.003 -0.02 -0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 0"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_l" xyz="0.024 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="EDL_l" f_max="10.74589" l_opt="0.01331852" l_ts="0.1206698" alpha_opt="0.3490659" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="tibiotarsus_l" xyz="0.004 -0.015 0"/>
        <predgait:point link="tibiotarsus_l" xyz="0.005 -0.082 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="0.004 -0.014 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="0.003 -0.05 0"/>
        <predgait:point link="digits_l" xyz="0.012 0.003 0"/>
    </predgait:muscle>
    <predgait:muscle name="FPP2_l" f_max="10.25459" l_opt="0.01270749" l_ts="0.1700186" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 -0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 -0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 -0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 0.001"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 0.002"/>
        <predgait:point link="digits_l" xyz="0.016 -0.005 0.004"/>
    </predgait:muscle>
    <predgait:muscle name="FPP3_l" f_max="14.38837" l_opt="0.012838" l_ts="0.1717648" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 -0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 -0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 -0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 -0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 -0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 0"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_l" xyz="0.018 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="FP2_l" f_max="3.871469" l_opt="0.01405354" l_ts="0.1629324" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 0.002"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 0.001"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0.001"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 0.002"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 0.003"/>
        <predgait:point link="digits_l" xyz="0.01 -0.005 0.005"/>
    </predgait:muscle>
    <predgait:muscle name="FP3_l" f_max="13.23285" l_opt="0.01418747" l_ts="0.1644852" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 0"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 0"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 0"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 0"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 0"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 0"/>
        <predgait:point link="digits_l" xyz="0.012 -0.005 0"/>
    </predgait:muscle>
    <predgait:muscle name="FP4_l" f_max="14.33901" l_opt="0.0140533" l_ts="0.1629297" alpha_opt="0.4363323" v_max="10" tau_act="0.015" tau_deact="0.06" tendon_stiffness="35" fiber_damping="0.01">
        <predgait:point link="femur_l" xyz="-0.001 -0.051 -0.004"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.001 -0.006 -0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.007 -0.03 -0.003"/>
        <predgait:point link="tibiotarsus_l" xyz="-0.0075 -0.093 -0.002"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.0075 -0.003 -0.002"/>
        <predgait:point link="tarsometatarsus_l" xyz="-0.006 -0.049 -0.002"/>
        <predgait:point link="digits_l" xyz="-6e-04 -0.0065 -0.003"/>
        <predgait:point link="digits_l" xyz="0.01 -0.005 -0.005"/>
    </predgait:muscle>
    <predgait:contact name="contact_r" link="digits_r" xyz="0.015 0.003 0" radius="0.01" stiffness="150000" dissipation="0.0387" static_friction="0.8" dynamic_friction="0.8" viscous_friction="0.5" transition_velocity="0.2" constant_contact_force="1e-05" hertz_smoothing="300" hunt_crossley_smoothing="50"/>
    <predgait:contact name="contact_l" link="digits_l" xyz="0.015 0.003 0" radius="0.01" stiffness="150000" dissipation="0.0387" static_friction="0.8" dynamic_friction="0.8" viscous_friction="0.5" transition_velocity="0.2" constant_contact_force="1e-05" hertz_smoothing="300" hunt_crossley_smoothing="50"/>
</robot>
