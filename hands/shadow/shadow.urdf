<?xml version="1.0"?>
<!--
  Shadow Dexterous Hand (E-series), RIGHT hand, primitive-geometry model for graspsynth.
  Written by hand from published numbers: body positions, orientations, joint axes and
  ranges of the MuJoCo Menagerie Shadow hand (shadow_hand/right_hand.xml, Apache-2.0;
  numbers only) as tabulated in shared/models/README.md section 2, with the primitive
  collision model of README section 2.2.

  Frames (as in the Menagerie model): the `palm` frame has its origin on the WRJ1 axis,
  +z toward the fingers, the palm (grasping side) facing -y, +x toward the first finger
  and thumb side.
  Root link `forearm`: a short stub of our own (cylinder r 0.030, z 0 .. 0.060) whose
  axes are parallel to the wrist and palm frames at zero wrist angles; WRJ2 sits at its
  top face (0, 0, 0.060), WRJ1 (the palm origin) 0.034 above that. So at the all-zero
  pose the palm frame is the forearm frame translated by (0, 0, 0.094).

  Every joint is independent: there are NO mimic elements. The coupling xFJ1 = xFJ2
  (FF, MF, RF, LF) lives in the sidecar shadow.yaml.
  Collision geometry is URDF primitives only; each capsule is a cylinder (along the link's
  z axis) plus two end spheres. Visual = collision. Masses are the Menagerie's rounded
  link masses (forearm stub 0.2 kg is our guess); inertias are those of the primitives.
  Units: metres, radians, kilograms.
-->
<robot name="shadow_right">

  <!-- ============================== forearm stub (root) ============================== -->
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.030" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="1.05e-04" ixy="0" ixz="0" iyy="1.05e-04" iyz="0" izz="9.0e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.030" rpy="0 0 0"/>
      <geometry><cylinder radius="0.030" length="0.060"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.030" rpy="0 0 0"/>
      <geometry><cylinder radius="0.030" length="0.060"/></geometry>
    </collision>
  </link>

  <!-- wrist radial/ulnar deviation, about +y -->
  <joint name="WRJ2" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 0 0.060" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.174533" effort="10" velocity="2"/>
  </joint>

  <link name="wrist">
    <inertial>
      <origin xyz="0 0 0.017" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.94e-05" ixy="0" ixz="0" iyy="5.42e-05" iyz="0" izz="4.69e-05"/>
    </inertial>
    <!-- WRJ2 housing: cylinder r 0.0135, length 0.030, axis along y -->
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
      <geometry><cylinder radius="0.0135" length="0.030"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
      <geometry><cylinder radius="0.0135" length="0.030"/></geometry>
    </collision>
    <!-- WRJ1 bearings: cylinders r 0.011, length 0.010, axis along x -->
    <visual>
      <origin xyz="-0.026 0 0.034" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.011" length="0.010"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.026 0 0.034" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.011" length="0.010"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.031 0 0.034" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.011" length="0.010"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.031 0 0.034" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.011" length="0.010"/></geometry>
    </collision>
    <!-- side struts: boxes 0.027 x 0.018 x 0.010, tilted +-45 deg about y -->
    <visual>
      <origin xyz="-0.021 0 0.011" rpy="0 0.7853981634 0"/>
      <geometry><box size="0.027 0.018 0.010"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.021 0 0.011" rpy="0 0.7853981634 0"/>
      <geometry><box size="0.027 0.018 0.010"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.026 0 0.010" rpy="0 -0.7853981634 0"/>
      <geometry><box size="0.027 0.018 0.010"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.026 0 0.010" rpy="0 -0.7853981634 0"/>
      <geometry><box size="0.027 0.018 0.010"/></geometry>
    </collision>
  </link>

  <!-- wrist flexion/extension, about +x; the palm frame origin is on this axis -->
  <joint name="WRJ1" type="revolute">
    <parent link="wrist"/>
    <child link="palm"/>
    <origin xyz="0 0 0.034" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.698132" upper="0.488692" effort="5" velocity="2"/>
  </joint>

  <!-- ================================ palm (fixed part) ================================ -->
  <link name="palm">
    <inertial>
      <origin xyz="0.011 0 0.040" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2.745e-04" ixy="0" ixz="0" iyy="3.562e-04" iyz="0" izz="1.105e-04"/>
    </inertial>
    <!-- main palm plate: x -0.020..0.042, y -0.012..0.012 (front face y = -0.012), z -0.011..0.091 -->
    <visual>
      <origin xyz="0.011 0 0.040" rpy="0 0 0"/>
      <geometry><box size="0.062 0.024 0.102"/></geometry>
    </visual>
    <collision name="palm_plate">
      <origin xyz="0.011 0 0.040" rpy="0 0 0"/>
      <geometry><box size="0.062 0.024 0.102"/></geometry>
    </collision>
    <!-- thumb-base block: x 0.021..0.042, y -0.022..0.005, z -0.011..0.013 -->
    <visual>
      <origin xyz="0.0315 -0.0085 0.001" rpy="0 0 0"/>
      <geometry><box size="0.021 0.027 0.024"/></geometry>
    </visual>
    <collision name="thumb_base_block">
      <origin xyz="0.0315 -0.0085 0.001" rpy="0 0 0"/>
      <geometry><box size="0.021 0.027 0.024"/></geometry>
    </collision>
  </link>

  <!-- ==================================== first finger (FF) ==================================== -->
  <joint name="FFJ4" type="revolute">
    <parent link="palm"/>
    <child link="ffknuckle"/>
    <origin xyz="0.033 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>

  <link name="ffknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.24e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.78e-07"/>
    </inertial>
    <!-- knuckle cylinder r 0.009, length 0.018, axis along x -->
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>

  <joint name="FFJ3" type="revolute">
    <parent link="ffknuckle"/>
    <child link="ffproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="ffproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.053e-05" ixy="0" ixz="0" iyy="1.053e-05" iyz="0" izz="1.215e-06"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.045 -->
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="FFJ2" type="revolute">
    <parent link="ffproximal"/>
    <child link="ffmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="ffmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.964e-06" ixy="0" ixz="0" iyy="2.964e-06" iyz="0" izz="6.885e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.025 -->
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <!-- coupled in the sidecar: FFJ1 = FFJ2 -->
  <joint name="FFJ1" type="revolute">
    <parent link="ffmiddle"/>
    <child link="ffdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="ffdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.013"/>
      <inertia ixx="2.361e-06" ixy="0" ixz="0" iyy="2.361e-06" iyz="0" izz="5.265e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.026 (tip point at 0.026) -->
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="fftip_fixed" type="fixed">
    <parent link="ffdistal"/>
    <child link="fftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="fftip"/>

  <!-- ==================================== middle finger (MF) ==================================== -->
  <joint name="MFJ4" type="revolute">
    <parent link="palm"/>
    <child link="mfknuckle"/>
    <origin xyz="0.011 0 0.099" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>

  <link name="mfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.24e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.78e-07"/>
    </inertial>
    <!-- knuckle cylinder r 0.009, length 0.018, axis along x -->
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>

  <joint name="MFJ3" type="revolute">
    <parent link="mfknuckle"/>
    <child link="mfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="mfproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.053e-05" ixy="0" ixz="0" iyy="1.053e-05" iyz="0" izz="1.215e-06"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.045 -->
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="MFJ2" type="revolute">
    <parent link="mfproximal"/>
    <child link="mfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="mfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.964e-06" ixy="0" ixz="0" iyy="2.964e-06" iyz="0" izz="6.885e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.025 -->
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <!-- coupled in the sidecar: MFJ1 = MFJ2 -->
  <joint name="MFJ1" type="revolute">
    <parent link="mfmiddle"/>
    <child link="mfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="mfdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.013"/>
      <inertia ixx="2.361e-06" ixy="0" ixz="0" iyy="2.361e-06" iyz="0" izz="5.265e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.026 (tip point at 0.026) -->
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="mftip_fixed" type="fixed">
    <parent link="mfdistal"/>
    <child link="mftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="mftip"/>

  <!-- ==================================== ring finger (RF) ==================================== -->
  <joint name="RFJ4" type="revolute">
    <parent link="palm"/>
    <child link="rfknuckle"/>
    <origin xyz="-0.011 0 0.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>

  <link name="rfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.24e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.78e-07"/>
    </inertial>
    <!-- knuckle cylinder r 0.009, length 0.018, axis along x -->
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>

  <joint name="RFJ3" type="revolute">
    <parent link="rfknuckle"/>
    <child link="rfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="rfproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.053e-05" ixy="0" ixz="0" iyy="1.053e-05" iyz="0" izz="1.215e-06"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.045 -->
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="RFJ2" type="revolute">
    <parent link="rfproximal"/>
    <child link="rfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="rfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.964e-06" ixy="0" ixz="0" iyy="2.964e-06" iyz="0" izz="6.885e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.025 -->
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <!-- coupled in the sidecar: RFJ1 = RFJ2 -->
  <joint name="RFJ1" type="revolute">
    <parent link="rfmiddle"/>
    <child link="rfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="rfdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.013"/>
      <inertia ixx="2.361e-06" ixy="0" ixz="0" iyy="2.361e-06" iyz="0" izz="5.265e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.026 (tip point at 0.026) -->
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="rftip_fixed" type="fixed">
    <parent link="rfdistal"/>
    <child link="rftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="rftip"/>

  <!-- ========================= little finger metacarpal (LFJ5) ========================= -->
  <!-- LFJ5 axis: 35 deg from +z toward +x -->
  <joint name="LFJ5" type="revolute">
    <parent link="palm"/>
    <child link="lfmetacarpal"/>
    <origin xyz="-0.033 0 0.02071" rpy="0 0 0"/>
    <axis xyz="0.5735764364 0 0.8191520443"/>
    <limit lower="0" upper="0.785398" effort="2" velocity="2"/>
  </joint>

  <link name="lfmetacarpal">
    <inertial>
      <origin xyz="0.002 0 0.033" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="7.69e-06" ixy="0" ixz="0" iyy="7.46e-06" iyz="0" izz="2.65e-06"/>
    </inertial>
    <!-- box 0.022 x 0.024 x 0.050 -->
    <visual>
      <origin xyz="0.002 0 0.033" rpy="0 0 0"/>
      <geometry><box size="0.022 0.024 0.050"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.002 0 0.033" rpy="0 0 0"/>
      <geometry><box size="0.022 0.024 0.050"/></geometry>
    </collision>
  </link>

  <!-- ==================================== little finger (LF), on the metacarpal ==================================== -->
  <joint name="LFJ4" type="revolute">
    <parent link="lfmetacarpal"/>
    <child link="lfknuckle"/>
    <origin xyz="0 0 0.06579" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2" velocity="2"/>
  </joint>

  <link name="lfknuckle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.24e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.78e-07"/>
    </inertial>
    <!-- knuckle cylinder r 0.009, length 0.018, axis along x -->
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963268 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>

  <joint name="LFJ3" type="revolute">
    <parent link="lfknuckle"/>
    <child link="lfproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="lfproximal">
    <inertial>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1.053e-05" ixy="0" ixz="0" iyy="1.053e-05" iyz="0" izz="1.215e-06"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.045 -->
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.045" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="LFJ2" type="revolute">
    <parent link="lfproximal"/>
    <child link="lfmiddle"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="lfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="2.964e-06" ixy="0" ixz="0" iyy="2.964e-06" iyz="0" izz="6.885e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.025 -->
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <!-- coupled in the sidecar: LFJ1 = LFJ2 -->
  <joint name="LFJ1" type="revolute">
    <parent link="lfmiddle"/>
    <child link="lfdistal"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="lfdistal">
    <inertial>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <mass value="0.013"/>
      <inertia ixx="2.361e-06" ixy="0" ixz="0" iyy="2.361e-06" iyz="0" izz="5.265e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.026 (tip point at 0.026) -->
    <visual>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.013" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.026"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.026" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <joint name="lftip_fixed" type="fixed">
    <parent link="lfdistal"/>
    <child link="lftip"/>
    <origin xyz="0 0 0.026" rpy="0 0 0"/>
  </joint>
  <link name="lftip"/>

  <!-- ====================================== thumb ====================================== -->
  <!-- thumb base: at (0.034, -0.00858, 0.029), frame turned 45 deg about +y (quaternion
       0.92388, 0, 0.382683, 0), so its z axis points up and out, (0.7071, 0, 0.7071).
       THJ5 rotates the thumb about its own long axis (-z of thbase); +value turns the
       THJ4 axis toward the palm side (-y) = toward opposition. -->
  <joint name="THJ5" type="revolute">
    <parent link="palm"/>
    <child link="thbase"/>
    <origin xyz="0.034 -0.00858 0.029" rpy="0 0.7853981634 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0472" upper="1.0472" effort="3" velocity="2"/>
  </joint>

  <link name="thbase">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="6.76e-07" ixy="0" ixz="0" iyy="6.76e-07" iyz="0" izz="6.76e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>

  <!-- THJ4: lifts the thumb out of the palm plane toward the palm side (-y local) -->
  <joint name="THJ4" type="revolute">
    <parent link="thbase"/>
    <child link="thproximal"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.22173" effort="2" velocity="2"/>
  </joint>

  <link name="thproximal">
    <inertial>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="1.2706e-05" ixy="0" ixz="0" iyy="1.2706e-05" iyz="0" izz="2.205e-06"/>
    </inertial>
    <!-- capsule r 0.0105 from z 0 to 0.038 -->
    <visual>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0105" length="0.038"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0105"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <geometry><sphere radius="0.0105"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.019" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0105" length="0.038"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0105"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.038" rpy="0 0 0"/>
      <geometry><sphere radius="0.0105"/></geometry>
    </collision>
  </link>

  <joint name="THJ3" type="revolute">
    <parent link="thproximal"/>
    <child link="thhub"/>
    <origin xyz="0 0 0.038" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.20944" upper="0.20944" effort="2" velocity="2"/>
  </joint>

  <link name="thhub">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.42e-07" ixy="0" ixz="0" iyy="2.42e-07" iyz="0" izz="2.42e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </collision>
  </link>

  <!-- THJ2: about -y of the hub; +value bends the thumb toward the hub's -x side -->
  <joint name="THJ2" type="revolute">
    <parent link="thhub"/>
    <child link="thmiddle"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="0.698132" effort="2" velocity="2"/>
  </joint>

  <link name="thmiddle">
    <inertial>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="4.572e-06" ixy="0" ixz="0" iyy="4.572e-06" iyz="0" izz="8.1e-07"/>
    </inertial>
    <!-- capsule r 0.009 from z 0 to 0.032 -->
    <visual>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.032"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.016" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.032"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.032" rpy="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>

  <!-- THJ1: the distal frame is turned -90 deg about z (quaternion 1, 0, 0, -1), so its
       +x axis is the middle link's -y: THJ1 bends in the same sense as THJ2 -->
  <joint name="THJ1" type="revolute">
    <parent link="thmiddle"/>
    <child link="thdistal"/>
    <origin xyz="0 0 0.032" rpy="0 0 -1.5707963268"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2" velocity="2"/>
  </joint>

  <link name="thdistal">
    <inertial>
      <origin xyz="0 0 0.01375" rpy="0 0 0"/>
      <mass value="0.017"/>
      <inertia ixx="3.447e-06" ixy="0" ixz="0" iyy="3.447e-06" iyz="0" izz="7.67e-07"/>
    </inertial>
    <!-- capsule r 0.0095 from z 0 to 0.0275 (tip point at 0.0275) -->
    <visual>
      <origin xyz="0 0 0.01375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.0275"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01375" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0095" length="0.0275"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><sphere radius="0.0095"/></geometry>
    </collision>
  </link>

  <joint name="thtip_fixed" type="fixed">
    <parent link="thdistal"/>
    <child link="thtip"/>
    <origin xyz="0 0 0.0275" rpy="0 0 0"/>
  </joint>
  <link name="thtip"/>

</robot>
