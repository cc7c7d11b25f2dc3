<!--
  The foot of thesis section 3.3 (eqs 3.18-3.24, Figure 3-3) and chapter 4: toe link, foot link
  L1 = 0.1 m (toe joint to ankle, heel at the ankle end), upper link L2 = 0.3 m (ankle to its top,
  frame {B}). Free in the x-z plane. See README.md.

  qpos = (root_x, root_z, root_pitch, toe, ankle) = (x_A, z_A, theta_f, theta_t, theta_a) exactly:
    - the planar root is on the toe link, whose frame is the thesis's toe frame {A} (origin at the
      toe joint, +x from the toe joint to the toe tip); root_pitch about +y (clockwise) is theta_f
      of eq 3.20;
    - "toe" and "ankle" turn about -y, i.e. counter-clockwise, like the thesis joints; "ankle" has
      ref = -pi/2 so that qpos0 (and the geometry below) is the upright upper link while
      qpos = theta_a of eq 3.18 (theta_a = 0 is the upper link folded back along the foot).
  theta_t = 0: toe and foot links in line (flat foot).
-->
<mujoco model="foot">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
    <site size="0.005"/>
    <default class="contact">
      <geom type="sphere" size="0.005" contype="1" conaffinity="1" friction="0.8 0.005 0.0001" rgba="0.2 0.2 0.2 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0 -2 3" dir="0 1 -1"/>
    <geom name="floor" type="plane" size="5 2 0.1" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"
          rgba="0.8 0.85 0.8 1"/>

    <body name="toe_link" pos="0 0 0">
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide" axis="0 0 1"/>
      <joint name="root_pitch" type="hinge" axis="0 1 0"/>
      <!-- 0.05 kg rod, 0.05 m long along +x, radius 0.01 m. -->
      <inertial pos="0.025 0 0" mass="0.05" diaginertia="2.5e-6 1.16666666666667e-5 1.16666666666667e-5"/>
      <geom name="toe_visual" type="capsule" fromto="0 0 0 0.05 0 0" size="0.006"/>
      <site name="ball" pos="0 0 0"/>
      <site name="toe_tip" pos="0.05 0 0"/>
      <geom name="ball" class="contact" pos="0 0 0"/>
      <geom name="toe_tip" class="contact" pos="0.05 0 0"/>

      <body name="foot_link" pos="0 0 0">
        <joint name="toe" type="hinge" axis="0 -1 0"/>
        <!-- 0.2 kg rod, L1 = 0.1 m back from the toe joint to the ankle, radius 0.01 m. -->
        <inertial pos="-0.05 0 0" mass="0.2" diaginertia="1e-5 1.71666666666667e-4 1.71666666666667e-4"/>
        <geom name="foot_visual" type="capsule" fromto="0 0 0 -0.1 0 0" size="0.008"/>
        <site name="heel" pos="-0.1 0 0"/>
        <geom name="heel" class="contact" pos="-0.1 0 0"/>

        <body name="upper_link" pos="-0.1 0 0">
          <joint name="ankle" type="hinge" axis="0 -1 0" ref="-1.5707963267948966"/>
          <!-- 3 kg rod, L2 = 0.3 m up from the ankle (drawn at qpos = ref), radius 0.02 m. -->
          <inertial pos="0 0 0.15" mass="3" diaginertia="0.0228 0.0228 0.0006"/>
          <geom name="upper_visual" type="capsule" fromto="0 0 0 0 0 0.3" size="0.012"/>
          <site name="top" pos="0 0 0.3"/>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- Flat on the floor (contact spheres touching), upper link upright. -->
    <key name="flat" qpos="0 0.005 0 0 -1.5707963267948966"/>
  </keyframe>
</mujoco>
