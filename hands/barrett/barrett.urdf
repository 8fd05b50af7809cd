<?xml version="1.0"?>
<!--
  Barrett hand (BH8-series), primitive-geometry model for graspsynth.
  Written by hand from published numbers (shared/models/README.md section 1.2:
  Barrett DH table A_w = 0.025, A1 = 0.050, A2 = 0.070, A3 = 0.050, Phi3 = 42 deg;
  base height Dw = 0.0754 from the mounting face, as in the CAD-derived ROS model).

  Frame of the root link `palm`: origin at the centre of the mounting face, +z = palm
  normal (approach direction), F3 on the -y side, F1 spread axis at +x, F2 at -x.
  Joint zero = fingers fully open FLAT: each inner (proximal) link horizontal, pointing
  radially outward (away from the palm axis), as in Barrett's DH table (Theta2 = 0 puts the
  inner link along the knuckle arm A1) and the dex-urdf/ROS model at q = 0. Closing 0..2.443
  (140 deg) raises it through vertical (pi/2) to 50 deg past vertical, above the palm. The
  distal joint's zero is the inner link's direction; its value 0.733 (= Phi3 = 42 deg) at the
  flat pose bends the fingertip 42 deg toward the closing side (dex-urdf: 41.8 deg).

  Every joint is independent: there are NO mimic elements. The couplings (F2 spread = F1
  spread; distal = proximal / 3 + 0.733 until the proximal link stops) live in the YAML
  sidecar barrett.yaml. Distal joint limits are absolute joint values [0.733, 1.548].

  Collision geometry is URDF primitives only. URDF has no capsule, so each capsule is a
  cylinder (along the link's z axis) plus two end spheres. Visual = collision.
  Masses are approximate (palm 1.1 kg, each finger link 0.1 kg); inertias are those of
  the primitives.
  Units: metres, radians, kilograms.
-->
<robot name="barrett">

  <!-- ============================== palm (fixed part) ============================== -->
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.040" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00114354" ixy="0" ixz="0" iyy="0.00114354" iyz="0" izz="0.00111375"/>
    </inertial>
    <!-- palm body: cylinder r 0.045, z 0 .. 0.080 -->
    <visual>
      <origin xyz="0 0 0.040" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.080"/></geometry>
    </visual>
    <collision name="palm_cylinder">
      <origin xyz="0 0 0.040" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.080"/></geometry>
    </collision>
    <!-- fixed F3 knuckle housing: x -0.013..0.013, y -0.065..-0.035, z 0.060..0.080 -->
    <visual>
      <origin xyz="0 -0.050 0.070" rpy="0 0 0"/>
      <geometry><box size="0.026 0.030 0.020"/></geometry>
    </visual>
    <collision name="f3_knuckle_housing">
      <origin xyz="0 -0.050 0.070" rpy="0 0 0"/>
      <geometry><box size="0.026 0.030 0.020"/></geometry>
    </collision>
  </link>

  <!-- ================================== finger F1 ================================== -->
  <!-- spread: about -z at (+0.025, 0, 0.0754); +value swings the knuckle from +y toward +x -->
  <joint name="f1_spread" type="revolute">
    <parent link="palm"/>
    <child link="f1_knuckle"/>
    <origin xyz="0.025 0 0.0754" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.14159265358979" effort="5" velocity="2"/>
  </joint>

  <link name="f1_knuckle">
    <inertial>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.33333e-05" ixy="0" ixz="0" iyy="8.54167e-06" iyz="0" izz="3.52083e-05"/>
    </inertial>
    <!-- radial knuckle arm along +y: x 0.025 x y 0.060 x z 0.020, y -0.005..0.055 -->
    <visual>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.060 0.020"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.060 0.020"/></geometry>
    </collision>
  </link>

  <!-- proximal (inner link) flex: about +x at A1 = 0.050 along the knuckle arm. The origin's
       roll -pi/2 turns the link's +z onto the knuckle's +y (radially outward): value 0 = flat,
       pi/2 = vertical (+z), 2.443 = 50 deg past vertical toward -y (the palm centre at spread 0) -->
  <joint name="f1_prox" type="revolute">
    <parent link="f1_knuckle"/>
    <child link="f1_proximal"/>
    <origin xyz="0 0.050 0" rpy="-1.5707963267949 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.443" effort="5" velocity="2"/>
  </joint>

  <link name="f1_proximal">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="5.66667e-05" ixy="0" ixz="0" iyy="5.85417e-05" iyz="0" izz="8.54167e-06"/>
    </inertial>
    <!-- inner link: 0.025 (x) x 0.020 (y) x 0.080 (z), z -0.005..0.075 -->
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.025 0.020 0.080"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.025 0.020 0.080"/></geometry>
    </collision>
  </link>

  <!-- distal (fingertip) flex: about +x at A2 = 0.070; absolute limits 0.733..1.548 (= 0.733 + 2.443/3, rounded up)
       (coupled in the sidecar: f1_dist = f1_prox / 3 + 0.733) -->
  <joint name="f1_dist" type="revolute">
    <parent link="f1_proximal"/>
    <child link="f1_distal"/>
    <origin xyz="0 0 0.070" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.733" upper="1.548" effort="5" velocity="2"/>
  </joint>

  <link name="f1_distal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.19313e-05" ixy="0" ixz="0" iyy="4.19313e-05" iyz="0" izz="4.5125e-06"/>
    </inertial>
    <!-- fingertip capsule r 0.0095 from (0,0,0) to (0,0,0.050) = cylinder + 2 spheres -->
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.050"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.050"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
  </link>

  <!-- fingertip point (A3 = 0.050 along the distal link), no geometry -->
  <joint name="f1_tip_fixed" type="fixed">
    <parent link="f1_distal"/>
    <child link="f1_tip"/>
    <origin xyz="0 0 0.050" rpy="0 0 0"/>
  </joint>
  <link name="f1_tip"/>

  <!-- ================================== finger F2 ================================== -->
  <!-- mirror of F1: spread about +z at (-0.025, 0, 0.0754); +value swings the knuckle
       from +y toward -x (coupled in the sidecar: f2_spread = f1_spread) -->
  <joint name="f2_spread" type="revolute">
    <parent link="palm"/>
    <child link="f2_knuckle"/>
    <origin xyz="-0.025 0 0.0754" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.14159265358979" effort="5" velocity="2"/>
  </joint>

  <link name="f2_knuckle">
    <inertial>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="3.33333e-05" ixy="0" ixz="0" iyy="8.54167e-06" iyz="0" izz="3.52083e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.060 0.020"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.025 0" rpy="0 0 0"/>
      <geometry><box size="0.025 0.060 0.020"/></geometry>
    </collision>
  </link>

  <joint name="f2_prox" type="revolute">
    <parent link="f2_knuckle"/>
    <child link="f2_proximal"/>
    <origin xyz="0 0.050 0" rpy="-1.5707963267949 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.443" effort="5" velocity="2"/>
  </joint>

  <link name="f2_proximal">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="5.66667e-05" ixy="0" ixz="0" iyy="5.85417e-05" iyz="0" izz="8.54167e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.025 0.020 0.080"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.025 0.020 0.080"/></geometry>
    </collision>
  </link>

  <joint name="f2_dist" type="revolute">
    <parent link="f2_proximal"/>
    <child link="f2_distal"/>
    <origin xyz="0 0 0.070" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.733" upper="1.548" effort="5" velocity="2"/>
  </joint>

  <link name="f2_distal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.19313e-05" ixy="0" ixz="0" iyy="4.19313e-05" iyz="0" izz="4.5125e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.050"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.050"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
  </link>

  <joint name="f2_tip_fixed" type="fixed">
    <parent link="f2_distal"/>
    <child link="f2_tip"/>
    <origin xyz="0 0 0.050" rpy="0 0 0"/>
  </joint>
  <link name="f2_tip"/>

  <!-- ================================== finger F3 ================================== -->
  <!-- no spread: the knuckle is part of the palm. Proximal flex about -x at
       (0, -0.050, 0.0754); the origin's roll +pi/2 turns the link's +z onto -y (radially
       outward): value 0 = flat, pi/2 = vertical, larger values toward +y (the palm centre) -->
  <joint name="f3_prox" type="revolute">
    <parent link="palm"/>
    <child link="f3_proximal"/>
    <origin xyz="0 -0.050 0.0754" rpy="1.5707963267949 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="2.443" effort="5" velocity="2"/>
  </joint>

  <link name="f3_proximal">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="5.66667e-05" ixy="0" ixz="0" iyy="5.85417e-05" iyz="0" izz="8.54167e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.025 0.020 0.080"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><box size="0.025 0.020 0.080"/></geometry>
    </collision>
  </link>

  <joint name="f3_dist" type="revolute">
    <parent link="f3_proximal"/>
    <child link="f3_distal"/>
    <origin xyz="0 0 0.070" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.733" upper="1.548" effort="5" velocity="2"/>
  </joint>

  <link name="f3_distal">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="4.19313e-05" ixy="0" ixz="0" iyy="4.19313e-05" iyz="0" izz="4.5125e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.050"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.050"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.050" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
  </link>

  <joint name="f3_tip_fixed" type="fixed">
    <parent link="f3_distal"/>
    <child link="f3_tip"/>
    <origin xyz="0 0 0.050" rpy="0 0 0"/>
  </joint>
  <link name="f3_tip"/>

</robot>
