<?xml version="1.0"?>
<!--
  Barrett Hand BH8-282 for grasp-viz.

  Authored for grasp-viz from the public kinematic facts collected in
  shared/reference/hand-kinematics.md (sections 1.1, 1.2 and 1.4). The kinematics are identical to
  Robotnik's bh282 description (barrett_hand_description): the same joint origins (xyz, rpy), axes,
  limits and mimic ratios, so forward kinematics agrees with bh282 link for link
  (palm = bh_base_link, knuckle_X = bh_finger_X1_link, proximal_X = bh_finger_X2_link,
  distal_X = bh_finger_X3_link). The palm is the root; bh282's dummy base_link / hand_base_link
  frames coincide with it and are left out.

  Geometry is our own: standard URDF primitives (box, cylinder) sized to the extents of the real
  parts. The planner takes one convex hull per link over all of its collision primitives, so the
  primitives are chosen so that their hull is a rounded approximation of each part. Visual and
  collision sets are the same primitives. See robots/barrett/README.md for the measured hull
  volumes and self-collision clearances.

  Units: metres, radians, kilograms. Effort (30) and velocity (2.0) limits are nominal, as upstream.

  Link frames: palm z points out of the palm (its top face is z = 0.060). In every knuckle frame
  z is the spread axis and the finger extends along -x. In proximal and distal frames z is the
  joint axis (flexion is a rotation about -z), the phalanx extends along -x and +y is the grasp
  (inner) side.

  4 independent DOF: spread_1, flex_1, flex_2, flex_3.
    spread_2 = 1.0 * spread_1 (opposite axis sign, so fingers 1 and 2 spread symmetrically)
    tip_X    = 0.3442622950819672 * flex_X  (= 0.84 / 2.44, the ratio of the two upper limits)
-->
<robot name="barrett_bh282">
  <material name="palm_grey"><color rgba="0.75 0.75 0.75 1.0"/></material>
  <material name="knuckle_dark"><color rgba="0.25 0.25 0.28 1.0"/></material>
  <material name="finger_blue"><color rgba="0.15 0.25 0.65 1.0"/></material>

  <!-- Inertials are nominal: plausible masses (about 1 kg in total), each spread uniformly over the
       link's convex hull (centre of mass and inertia about it, in link axes). Not measured data. -->
  <link name="palm">
    <!-- palm: cylinder r 0.0445, z in [0, 0.060], like the real part's bounding box -->
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.000477" ixy="0" ixz="0" iyy="0.000477" iyz="0" izz="0.000593"/>
    </inertial>
    <visual name="body">
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0445" length="0.06"/></geometry>
      <material name="palm_grey"/>
    </visual>
    <collision name="body">
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0445" length="0.06"/></geometry>
    </collision>
  </link>
  <!-- finger 3 (bh282 finger 3x): no spread; its knuckle is fixed to the palm -->
  <joint name="knuckle_3_fixed" type="fixed">
    <parent link="palm"/>
    <child link="knuckle_3"/>
    <origin xyz="0 0 0.0252" rpy="0 0 -1.570796327"/>
  </joint>
  <link name="knuckle_3">
    <!-- fixed knuckle bracket of finger 3 -->
    <inertial>
      <origin xyz="-0.0476 0 0.0216" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="4.93e-06" ixy="0" ixz="3.37e-07" iyy="5.24e-06" iyz="0" izz="2.73e-06"/>
    </inertial>
    <!-- x in [-0.0612, -0.0352], z in [0.010, 0.030]; 22 mm wide (real part 24) for clearance to knuckles 1 and 2 at spread = pi -->
    <visual name="block">
      <origin xyz="-0.0482 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.026 0.022 0.02"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <!-- foot on the palm, x in [-0.0452, -0.0352], z in [0, 0.010]; the hull slopes from it to the block -->
    <visual name="foot">
      <origin xyz="-0.0402 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.01 0.022 0.01"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <!-- rounded top (z up to 0.043) around the flex axis region -->
    <visual name="boss">
      <origin xyz="-0.0482 0 0.03" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.013" length="0.022"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <collision name="block">
      <origin xyz="-0.0482 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.026 0.022 0.02"/></geometry>
    </collision>
    <collision name="foot">
      <origin xyz="-0.0402 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.01 0.022 0.01"/></geometry>
    </collision>
    <collision name="boss">
      <origin xyz="-0.0482 0 0.03" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.013" length="0.022"/></geometry>
    </collision>
  </link>
  <!-- finger 1 (bh282 finger 1x): spread about the palm normal -->
  <joint name="spread_1" type="revolute">
    <parent link="palm"/>
    <child link="knuckle_1"/>
    <origin xyz="-0.025 0 0.0252" rpy="0 0 1.5708"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.1416" effort="30.0" velocity="2.0"/>
  </joint>
  <link name="knuckle_1">
    <inertial>
      <origin xyz="-0.0278 0 0.0205" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.28e-05" ixy="0" ixz="5.75e-06" iyy="3.64e-05" iyz="0" izz="2.92e-05"/>
    </inertial>
    <!-- hub around the spread axis (link z), z in [-0.005, 0.030] -->
    <visual name="hub">
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0123" length="0.035"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <!-- boss around the flex axis (along link y), radius 15 mm; 23.6 mm wide (real part 24.6) so it keeps 2 mm from knuckle_3 even at spread = pi -->
    <visual name="flex_boss">
      <origin xyz="-0.05 0 0.0339" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.0236"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <!-- squares off the outer lower corner: x in [-0.065, -0.040], z in [0.008, 0.0339] -->
    <visual name="nose">
      <origin xyz="-0.0525 0 0.02095" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0236 0.0259"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <collision name="hub">
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0123" length="0.035"/></geometry>
    </collision>
    <collision name="flex_boss">
      <origin xyz="-0.05 0 0.0339" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.0236"/></geometry>
    </collision>
    <collision name="nose">
      <origin xyz="-0.0525 0 0.02095" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0236 0.0259"/></geometry>
    </collision>
  </link>
  <!-- flexion of finger 1 -->
  <joint name="flex_1" type="revolute">
    <parent link="knuckle_1"/>
    <child link="proximal_1"/>
    <origin xyz="-0.05 0 0.0339" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="2.44" effort="30.0" velocity="2.0"/>
  </joint>
  <link name="proximal_1">
    <inertial>
      <origin xyz="-0.0398 0.0011 0.0008" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.52e-06" ixy="9.39e-07" ixz="0" iyy="2.11e-05" iyz="0" izz="2.21e-05"/>
    </inertial>
    <!-- x in [-0.0255, -0.005], y in [-0.0125, 0.009]: stops 5 mm short of the flex axis and is chamfered on the grasp side, so it clears the palm cylinder (see README) -->
    <visual name="root">
      <origin xyz="-0.01525 -0.00175 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0205 0.0215 0.021"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <!-- x in [-0.0546, -0.0255], y in [-0.0125, 0.015] (grasp side +y bulges to 15 mm) -->
    <visual name="shank">
      <origin xyz="-0.04005 0.00125 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.0275 0.021"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <!-- rounded end around the distal joint axis (link z) -->
    <visual name="distal_boss">
      <origin xyz="-0.069936 0.003 0.0008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.018"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <collision name="root">
      <origin xyz="-0.01525 -0.00175 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0205 0.0215 0.021"/></geometry>
    </collision>
    <collision name="shank">
      <origin xyz="-0.04005 0.00125 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.0275 0.021"/></geometry>
    </collision>
    <collision name="distal_boss">
      <origin xyz="-0.069936 0.003 0.0008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.018"/></geometry>
    </collision>
  </link>
  <!-- distal joint of finger 1, coupled to flex_1 -->
  <joint name="tip_1" type="revolute">
    <parent link="proximal_1"/>
    <child link="distal_1"/>
    <origin xyz="-0.069936 0.003 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.84" effort="30.0" velocity="2.0"/>
    <mimic joint="flex_1" multiplier="0.3442622950819672" offset="0"/>
  </joint>
  <link name="distal_1">
    <inertial>
      <origin xyz="-0.0188 0.0152 0.0006" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.74e-06" ixy="6.04e-06" ixz="0" iyy="1.04e-05" iyz="0" izz="1.46e-05"/>
    </inertial>
    <!-- around the distal joint axis (link z), z in [-0.0109, 0.0121] -->
    <visual name="boss">
      <origin xyz="0 0 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <!-- the bent (about 40 deg) blade from the joint to the tip centre (-0.0382, 0.0308) -->
    <visual name="blade">
      <origin xyz="-0.0191 0.0154 0.0006" rpy="0 0 2.463033"/>
      <geometry><box size="0.04907 0.019 0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <!-- tip rounded in the flexion plane -->
    <visual name="tip">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.013"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <!-- with 'tip', chamfers the tip across its thickness -->
    <visual name="tip_core">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <collision name="boss">
      <origin xyz="0 0 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.023"/></geometry>
    </collision>
    <collision name="blade">
      <origin xyz="-0.0191 0.0154 0.0006" rpy="0 0 2.463033"/>
      <geometry><box size="0.04907 0.019 0.023"/></geometry>
    </collision>
    <collision name="tip">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.013"/></geometry>
    </collision>
    <collision name="tip_core">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.023"/></geometry>
    </collision>
  </link>
  <!-- finger 2 (bh282 finger 2x): spread about the palm normal; mirrors spread_1 -->
  <joint name="spread_2" type="revolute">
    <parent link="palm"/>
    <child link="knuckle_2"/>
    <origin xyz="0.025 0 0.0252" rpy="0 0 1.5708"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.1416" effort="30.0" velocity="2.0"/>
    <mimic joint="spread_1" multiplier="1" offset="0"/>
  </joint>
  <link name="knuckle_2">
    <!-- same primitives as knuckle_1 -->
    <inertial>
      <origin xyz="-0.0278 0 0.0205" rpy="0 0 0"/>
      <mass value="0.06"/>
      <inertia ixx="1.28e-05" ixy="0" ixz="5.75e-06" iyy="3.64e-05" iyz="0" izz="2.92e-05"/>
    </inertial>
    <visual name="hub">
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0123" length="0.035"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <visual name="flex_boss">
      <origin xyz="-0.05 0 0.0339" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.0236"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <visual name="nose">
      <origin xyz="-0.0525 0 0.02095" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0236 0.0259"/></geometry>
      <material name="knuckle_dark"/>
    </visual>
    <collision name="hub">
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0123" length="0.035"/></geometry>
    </collision>
    <collision name="flex_boss">
      <origin xyz="-0.05 0 0.0339" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.015" length="0.0236"/></geometry>
    </collision>
    <collision name="nose">
      <origin xyz="-0.0525 0 0.02095" rpy="0 0 0"/>
      <geometry><box size="0.025 0.0236 0.0259"/></geometry>
    </collision>
  </link>
  <!-- flexion of finger 2 -->
  <joint name="flex_2" type="revolute">
    <parent link="knuckle_2"/>
    <child link="proximal_2"/>
    <origin xyz="-0.05 0 0.0339" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="2.44" effort="30.0" velocity="2.0"/>
  </joint>
  <link name="proximal_2">
    <!-- same primitives as proximal_1 -->
    <inertial>
      <origin xyz="-0.0398 0.0011 0.0008" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.52e-06" ixy="9.39e-07" ixz="0" iyy="2.11e-05" iyz="0" izz="2.21e-05"/>
    </inertial>
    <visual name="root">
      <origin xyz="-0.01525 -0.00175 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0205 0.0215 0.021"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="shank">
      <origin xyz="-0.04005 0.00125 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.0275 0.021"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="distal_boss">
      <origin xyz="-0.069936 0.003 0.0008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.018"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <collision name="root">
      <origin xyz="-0.01525 -0.00175 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0205 0.0215 0.021"/></geometry>
    </collision>
    <collision name="shank">
      <origin xyz="-0.04005 0.00125 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.0275 0.021"/></geometry>
    </collision>
    <collision name="distal_boss">
      <origin xyz="-0.069936 0.003 0.0008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.018"/></geometry>
    </collision>
  </link>
  <!-- distal joint of finger 2, coupled to flex_2 -->
  <joint name="tip_2" type="revolute">
    <parent link="proximal_2"/>
    <child link="distal_2"/>
    <origin xyz="-0.069936 0.003 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.84" effort="30.0" velocity="2.0"/>
    <mimic joint="flex_2" multiplier="0.3442622950819672" offset="0"/>
  </joint>
  <link name="distal_2">
    <!-- same primitives as distal_1 -->
    <inertial>
      <origin xyz="-0.0188 0.0152 0.0006" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.74e-06" ixy="6.04e-06" ixz="0" iyy="1.04e-05" iyz="0" izz="1.46e-05"/>
    </inertial>
    <visual name="boss">
      <origin xyz="0 0 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="blade">
      <origin xyz="-0.0191 0.0154 0.0006" rpy="0 0 2.463033"/>
      <geometry><box size="0.04907 0.019 0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="tip">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.013"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="tip_core">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <collision name="boss">
      <origin xyz="0 0 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.023"/></geometry>
    </collision>
    <collision name="blade">
      <origin xyz="-0.0191 0.0154 0.0006" rpy="0 0 2.463033"/>
      <geometry><box size="0.04907 0.019 0.023"/></geometry>
    </collision>
    <collision name="tip">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.013"/></geometry>
    </collision>
    <collision name="tip_core">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.023"/></geometry>
    </collision>
  </link>
  <!-- flexion of finger 3 -->
  <joint name="flex_3" type="revolute">
    <parent link="knuckle_3"/>
    <child link="proximal_3"/>
    <origin xyz="-0.05 0 0.0339" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="2.44" effort="30.0" velocity="2.0"/>
  </joint>
  <link name="proximal_3">
    <!-- same primitives as proximal_1 -->
    <inertial>
      <origin xyz="-0.0398 0.0011 0.0008" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.52e-06" ixy="9.39e-07" ixz="0" iyy="2.11e-05" iyz="0" izz="2.21e-05"/>
    </inertial>
    <visual name="root">
      <origin xyz="-0.01525 -0.00175 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0205 0.0215 0.021"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="shank">
      <origin xyz="-0.04005 0.00125 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.0275 0.021"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="distal_boss">
      <origin xyz="-0.069936 0.003 0.0008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.018"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <collision name="root">
      <origin xyz="-0.01525 -0.00175 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0205 0.0215 0.021"/></geometry>
    </collision>
    <collision name="shank">
      <origin xyz="-0.04005 0.00125 0.0008" rpy="0 0 0"/>
      <geometry><box size="0.0291 0.0275 0.021"/></geometry>
    </collision>
    <collision name="distal_boss">
      <origin xyz="-0.069936 0.003 0.0008" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.018"/></geometry>
    </collision>
  </link>
  <!-- distal joint of finger 3, coupled to flex_3 -->
  <joint name="tip_3" type="revolute">
    <parent link="proximal_3"/>
    <child link="distal_3"/>
    <origin xyz="-0.069936 0.003 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="0.84" effort="30.0" velocity="2.0"/>
    <mimic joint="flex_3" multiplier="0.3442622950819672" offset="0"/>
  </joint>
  <link name="distal_3">
    <!-- same primitives as distal_1 -->
    <inertial>
      <origin xyz="-0.0188 0.0152 0.0006" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="7.74e-06" ixy="6.04e-06" ixz="0" iyy="1.04e-05" iyz="0" izz="1.46e-05"/>
    </inertial>
    <visual name="boss">
      <origin xyz="0 0 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="blade">
      <origin xyz="-0.0191 0.0154 0.0006" rpy="0 0 2.463033"/>
      <geometry><box size="0.04907 0.019 0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="tip">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.013"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <visual name="tip_core">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.023"/></geometry>
      <material name="finger_blue"/>
    </visual>
    <collision name="boss">
      <origin xyz="0 0 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.023"/></geometry>
    </collision>
    <collision name="blade">
      <origin xyz="-0.0191 0.0154 0.0006" rpy="0 0 2.463033"/>
      <geometry><box size="0.04907 0.019 0.023"/></geometry>
    </collision>
    <collision name="tip">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.013"/></geometry>
    </collision>
    <collision name="tip_core">
      <origin xyz="-0.0382 0.0308 0.0006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.006" length="0.023"/></geometry>
    </collision>
  </link>
</robot>
