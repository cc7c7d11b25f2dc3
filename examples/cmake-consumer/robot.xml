<!--
  A one-leg planar robot for examples/cmake-consumer: a 4.6 kg torso held upright by a boom (it
  slides in x and z, it cannot pitch), a thigh and a shin of 0.25 m and 0.1 kg each, a point foot
  of radius 0.01 m. MuJoCo 2.2 MJCF, SI units, the conventions of models/robots/README.md: no MJCF
  actuators (vmc applies the joint torques), only the foot and the floor collide, the foot site's
  size is its contact radius.

  qpos = qvel index (nq = nv = 4): root_x, root_z (the hip point's x and z directly), hip, knee.
  All zero: leg hanging straight down. Hinges about +y turn +z toward +x (clockwise, x right, z up):
  a positive hip swings the foot toward -x; a positive knee bends the knee forward.
  Foot relative to the hip:  x = -(L sin q_hip + L sin(q_hip + q_knee)),
                             z = -(L cos q_hip + L cos(q_hip + q_knee)),  L = 0.25 m.
-->
<mujoco model="one_leg">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
  </default>

  <worldbody>
    <light pos="0 -2 3" dir="0 1 -1"/>
    <geom name="floor" type="plane" size="5 2 0.1" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"
          rgba="0.8 0.85 0.8 1"/>

    <body name="torso" pos="0 0 0">
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide" axis="0 0 1"/>
      <!-- 4.6 kg box 0.2 x 0.1 x 0.1 m centred 5 cm above the hip point. -->
      <inertial pos="0 0 0.05" mass="4.6" diaginertia="0.00767 0.0192 0.0192"/>
      <geom name="torso_visual" type="box" pos="0 0 0.05" size="0.1 0.05 0.05"/>

      <body name="thigh" pos="0 0 0">
        <joint name="hip" type="hinge" axis="0 1 0"/>
        <!-- 0.1 kg rod, 0.25 m down from the hip: I = m L^2 / 12 about its centre. -->
        <inertial pos="0 0 -0.125" mass="0.1" diaginertia="5.21e-4 5.21e-4 1e-6"/>
        <geom name="thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.01"/>

        <body name="shin" pos="0 0 -0.25">
          <joint name="knee" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.125" mass="0.1" diaginertia="5.21e-4 5.21e-4 1e-6"/>
          <geom name="shin_visual" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.008"/>
          <site name="foot" pos="0 0 -0.25" size="0.01"/>
          <geom name="foot" type="sphere" pos="0 0 -0.25" size="0.01" contype="1" conaffinity="1"
                friction="0.8 0.005 0.0001" rgba="0.2 0.2 0.2 1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
