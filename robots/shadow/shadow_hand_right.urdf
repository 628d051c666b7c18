<?xml version="1.0"?>
<!--
  Shadow Dexterous Hand E3M5, right hand, for grasp-viz: palm as the root, no wrist or forearm.
  Independent variant: 22 finger joints, all independent.

  Written by examples/generate_shadow_hulls.rs (do not edit by hand; re-run it). Kinematics
  (joint origins, axes, limits) from shared/reference/hand-kinematics.md section 2.1: the same as
  sr_common's sr_hand_E3M5_right.urdf and dex-urdf's shadow_hand_right.urdf (palm frame = rh_palm),
  with dex-urdf's joint names. Effort (N m) and velocity (rad/s) limits as in dex-urdf's file:
  2 on every finger joint and LFJ5; thumb THJ5 5, THJ4 3, THJ3 2, THJ2 2, THJ1 1.

  Geometry: one convex hull per link (hulls/*.obj), simplified from the hull of the collision
  geometry of the dex-urdf description (Apache-2.0, Copyright 2022 Shadow Robot Company Ltd,
  modified by the dex-urdf authors; see LICENSE and README.md). The same hull is the visual.
  thbase and the tip frames have no geometry.

  Inertials are nominal: the upstream masses spread uniformly over our hulls. Not measured data.
  Units: metres, radians, kilograms.
-->
<robot name="shadow_hand_right">
  <material name="shadow_grey"><color rgba="0.6 0.6 0.62 1.0"/></material>
  <link name="palm">
    <inertial>
      <origin xyz="0.005510 -0.002556 0.039333" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2.2412e-4" ixy="6.2592e-6" ixz="-1.7410e-5" iyy="3.4463e-4" iyz="-7.0902e-6" izz="1.6488e-4"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/palm.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/palm.obj"/></geometry>
    </collision>
  </link>
  <joint name="FFJ4" type="revolute">
    <parent link="palm"/>
    <child link="ffknuckle"/>
    <origin xyz="0.033 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="2" velocity="2"/>
  </joint>
  <link name="ffknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.5075e-7" ixy="0" ixz="0" iyy="2.2137e-7" iyz="0" izz="2.2137e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
    </collision>
  </link>
  <joint name="FFJ3" type="revolute">
    <parent link="ffknuckle"/>
    <child link="ffproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2617993877991494" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="ffproximal">
    <inertial>
      <origin xyz="0 0 0.025000" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.3675e-6" ixy="0" ixz="0" iyy="4.3675e-6" iyz="0" izz="7.3505e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
    </collision>
  </link>
  <joint name="FFJ2" type="revolute">
    <parent link="ffproximal"/>
    <child link="ffmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="ffmiddle">
    <inertial>
      <origin xyz="-0.000038 0.000026 0.012512" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="1.8371e-6" ixy="-1.3764e-9" ixz="-3.9231e-10" iyy="1.8341e-6" iyz="1.4572e-9" izz="3.7620e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
    </collision>
  </link>
  <joint name="FFJ1" type="revolute">
    <parent link="ffmiddle"/>
    <child link="ffdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="ffdistal">
    <inertial>
      <origin xyz="-0.000032 0.000333 0.016988" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.0852e-7" ixy="-7.4627e-10" ixz="9.7634e-10" iyy="7.5737e-7" iyz="-1.8025e-8" izz="3.4468e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
    </collision>
  </link>
  <joint name="FFtip" type="fixed">
    <parent link="ffdistal"/>
    <child link="fftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="fftip">
  </link>
  <joint name="MFJ4" type="revolute">
    <parent link="palm"/>
    <child link="mfknuckle"/>
    <origin xyz="0.011 0 0.099" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="2" velocity="2"/>
  </joint>
  <link name="mfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.5075e-7" ixy="0" ixz="0" iyy="2.2137e-7" iyz="0" izz="2.2137e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
    </collision>
  </link>
  <joint name="MFJ3" type="revolute">
    <parent link="mfknuckle"/>
    <child link="mfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2617993877991494" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="mfproximal">
    <inertial>
      <origin xyz="0 0 0.025000" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.3675e-6" ixy="0" ixz="0" iyy="4.3675e-6" iyz="0" izz="7.3505e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
    </collision>
  </link>
  <joint name="MFJ2" type="revolute">
    <parent link="mfproximal"/>
    <child link="mfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="mfmiddle">
    <inertial>
      <origin xyz="-0.000038 0.000026 0.012512" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="1.8371e-6" ixy="-1.3764e-9" ixz="-3.9231e-10" iyy="1.8341e-6" iyz="1.4572e-9" izz="3.7620e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
    </collision>
  </link>
  <joint name="MFJ1" type="revolute">
    <parent link="mfmiddle"/>
    <child link="mfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="mfdistal">
    <inertial>
      <origin xyz="-0.000032 0.000333 0.016988" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.0852e-7" ixy="-7.4627e-10" ixz="9.7634e-10" iyy="7.5737e-7" iyz="-1.8025e-8" izz="3.4468e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
    </collision>
  </link>
  <joint name="MFtip" type="fixed">
    <parent link="mfdistal"/>
    <child link="mftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="mftip">
  </link>
  <joint name="RFJ4" type="revolute">
    <parent link="palm"/>
    <child link="rfknuckle"/>
    <origin xyz="-0.011 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="2" velocity="2"/>
  </joint>
  <link name="rfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.5075e-7" ixy="0" ixz="0" iyy="2.2137e-7" iyz="0" izz="2.2137e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
    </collision>
  </link>
  <joint name="RFJ3" type="revolute">
    <parent link="rfknuckle"/>
    <child link="rfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2617993877991494" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="rfproximal">
    <inertial>
      <origin xyz="0 0 0.025000" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.3675e-6" ixy="0" ixz="0" iyy="4.3675e-6" iyz="0" izz="7.3505e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
    </collision>
  </link>
  <joint name="RFJ2" type="revolute">
    <parent link="rfproximal"/>
    <child link="rfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="rfmiddle">
    <inertial>
      <origin xyz="-0.000038 0.000026 0.012512" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="1.8371e-6" ixy="-1.3764e-9" ixz="-3.9231e-10" iyy="1.8341e-6" iyz="1.4572e-9" izz="3.7620e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
    </collision>
  </link>
  <joint name="RFJ1" type="revolute">
    <parent link="rfmiddle"/>
    <child link="rfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="rfdistal">
    <inertial>
      <origin xyz="-0.000032 0.000333 0.016988" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.0852e-7" ixy="-7.4627e-10" ixz="9.7634e-10" iyy="7.5737e-7" iyz="-1.8025e-8" izz="3.4468e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
    </collision>
  </link>
  <joint name="RFtip" type="fixed">
    <parent link="rfdistal"/>
    <child link="rftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="rftip">
  </link>
  <joint name="LFJ5" type="revolute">
    <parent link="palm"/>
    <child link="lfmetacarpal"/>
    <origin xyz="-0.033 0 0.02071" rpy="0 -0.9599 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.7853981633974483" effort="2" velocity="2"/>
  </joint>
  <link name="lfmetacarpal">
    <inertial>
      <origin xyz="0.026986 0 0.019000" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="3.2996e-6" ixy="0" ixz="-1.4988e-6" iyy="4.8100e-6" iyz="0" izz="4.3904e-6"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/lfmetacarpal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/lfmetacarpal.obj"/></geometry>
    </collision>
  </link>
  <joint name="LFJ4" type="revolute">
    <parent link="lfmetacarpal"/>
    <child link="lfknuckle"/>
    <origin xyz="0.05397275 0 0.03779463" rpy="0 0.9599 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="2" velocity="2"/>
  </joint>
  <link name="lfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.5075e-7" ixy="0" ixz="0" iyy="2.2137e-7" iyz="0" izz="2.2137e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/knuckle.obj"/></geometry>
    </collision>
  </link>
  <joint name="LFJ3" type="revolute">
    <parent link="lfknuckle"/>
    <child link="lfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2617993877991494" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="lfproximal">
    <inertial>
      <origin xyz="0 0 0.025000" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.3675e-6" ixy="0" ixz="0" iyy="4.3675e-6" iyz="0" izz="7.3505e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/proximal.obj"/></geometry>
    </collision>
  </link>
  <joint name="LFJ2" type="revolute">
    <parent link="lfproximal"/>
    <child link="lfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="lfmiddle">
    <inertial>
      <origin xyz="-0.000038 0.000026 0.012512" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="1.8371e-6" ixy="-1.3764e-9" ixz="-3.9231e-10" iyy="1.8341e-6" iyz="1.4572e-9" izz="3.7620e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/middle.obj"/></geometry>
    </collision>
  </link>
  <joint name="LFJ1" type="revolute">
    <parent link="lfmiddle"/>
    <child link="lfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5707963267948966" effort="2" velocity="2"/>
  </joint>
  <link name="lfdistal">
    <inertial>
      <origin xyz="-0.000032 0.000333 0.016988" rpy="0 0 0"/>
      <mass value="0.012"/>
      <inertia ixx="7.0852e-7" ixy="-7.4627e-10" ixz="9.7634e-10" iyy="7.5737e-7" iyz="-1.8025e-8" izz="3.4468e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/distal.obj"/></geometry>
    </collision>
  </link>
  <joint name="LFtip" type="fixed">
    <parent link="lfdistal"/>
    <child link="lftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="lftip">
  </link>
  <joint name="THJ5" type="revolute">
    <parent link="palm"/>
    <child link="thbase"/>
    <origin xyz="0.034 -0.00858 0.029" rpy="-0.7853981633974483 0 -1.5707963267948966"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0471975511965976" upper="1.0471975511965976" effort="5" velocity="4"/>
  </joint>
  <link name="thbase">
    <inertial>
      <mass value="0.010"/>
      <inertia ixx="1.6e-07" ixy="0" ixz="0" iyy="1.6e-07" iyz="0" izz="1.6e-07"/>
    </inertial>
  </link>
  <joint name="THJ4" type="revolute">
    <parent link="thbase"/>
    <child link="thproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.2217304763960306" effort="3" velocity="4"/>
  </joint>
  <link name="thproximal">
    <inertial>
      <origin xyz="0.000010 0.000017 0.009084" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="6.0107e-6" ixy="2.0267e-9" ixz="4.4942e-9" iyy="5.9927e-6" iyz="-5.2929e-9" izz="2.6353e-6"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/thproximal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/thproximal.obj"/></geometry>
    </collision>
  </link>
  <joint name="THJ3" type="revolute">
    <parent link="thproximal"/>
    <child link="thhub"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.20943951023931956" upper="0.20943951023931956" effort="2" velocity="4"/>
  </joint>
  <link name="thhub">
    <inertial>
      <origin xyz="-0.000024 -0.000012 -0.000027" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="1.8495e-7" ixy="-6.1484e-10" ixz="4.7677e-10" iyy="1.8496e-7" iyz="2.3980e-10" izz="1.9033e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/thhub.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/thhub.obj"/></geometry>
    </collision>
  </link>
  <joint name="THJ2" type="revolute">
    <parent link="thhub"/>
    <child link="thmiddle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="2" velocity="2"/>
  </joint>
  <link name="thmiddle">
    <inertial>
      <origin xyz="-0.000018 -0.000019 0.024321" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2.0903e-6" ixy="1.9164e-9" ixz="5.5493e-10" iyy="1.9487e-6" iyz="1.2409e-9" izz="1.0702e-6"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/thmiddle.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/thmiddle.obj"/></geometry>
    </collision>
  </link>
  <joint name="THJ1" type="revolute">
    <parent link="thmiddle"/>
    <child link="thdistal"/>
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2617993877991494" upper="1.5707963267948966" effort="1" velocity="4"/>
  </joint>
  <link name="thdistal">
    <inertial>
      <origin xyz="-0.000021 0.001083 0.018628" rpy="0 0 0"/>
      <mass value="0.016"/>
      <inertia ixx="1.1633e-6" ixy="3.0484e-9" ixz="-2.0849e-9" iyy="1.2772e-6" iyz="4.2197e-9" izz="6.8527e-7"/>
    </inertial>
    <visual>
      <geometry><mesh filename="hulls/thdistal.obj"/></geometry>
      <material name="shadow_grey"/>
    </visual>
    <collision>
      <geometry><mesh filename="hulls/thdistal.obj"/></geometry>
    </collision>
  </link>
  <joint name="THtip" type="fixed">
    <parent link="thdistal"/>
    <child link="thtip"/>
    <origin xyz="0 0 0.0275" rpy="0 0 0"/>
  </joint>
  <link name="thtip">
  </link>
</robot>
