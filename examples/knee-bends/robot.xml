<!--
  Spring Turkey (Pratt 1995, section 9.1): planar biped held in the sagittal x-z plane by a boom,
  10 kg, point feet, actuated hips and knees. See README.md for the numbers and the sign conventions.

  qpos = (root_x, root_z, root_pitch, left_hip, left_knee, right_hip, right_knee); root_x, root_z are
  the hip point (the boom pivot; the torso centre of mass is 5 cm above it) in world x, z (m).
  Hinges about +y: a positive angle turns +z toward +x (clockwise seen with x right, z up).
  Knee bent forward (knee in front of the hip-foot line, walking toward +x) is knee > 0.
  No actuators, damping or armature: joint torques enter through qfrc_applied.
-->
<mujoco model="spring_turkey">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <default>
    <!-- Everything is visual unless it is a foot or the floor. -->
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
    <default class="foot">
      <geom type="sphere" size="0.01" contype="1" conaffinity="1" friction="0.8 0.005 0.0001" rgba="0.2 0.2 0.2 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0 -2 3" dir="0 1 -1"/>
    <geom name="floor" type="plane" size="10 2 0.1" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"
          rgba="0.8 0.85 0.8 1"/>

    <body name="torso" pos="0 0 0">
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide" axis="0 0 1"/>
      <joint name="root_pitch" type="hinge" axis="0 1 0"/>
      <!-- 8 kg (the motors), centre of mass 5 cm above the hip point; inertia of a 0.2 x 0.1 x 0.2 m box. -->
      <inertial pos="0 0 0.05" mass="8" diaginertia="0.0333333333333333 0.0533333333333333 0.0333333333333333"/>
      <geom name="torso_visual" type="box" size="0.1 0.05 0.1" pos="0 0 0.1"/>

      <body name="left_thigh" pos="0 0.08 0">
        <joint name="left_hip" type="hinge" axis="0 1 0"/>
        <!-- 0.5 kg rod of 0.30 m (radius 0.02 m cylinder): I = m (3 r^2 + L^2) / 12 across, m r^2 / 2 along. -->
        <inertial pos="0 0 -0.15" mass="0.5" diaginertia="0.0038 0.0038 0.0001"/>
        <geom name="left_thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.30" size="0.015"/>
        <body name="left_shin" pos="0 0 -0.30">
          <joint name="left_knee" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.15" mass="0.5" diaginertia="0.0038 0.0038 0.0001"/>
          <geom name="left_shin_visual" type="capsule" fromto="0 0 0 0 0 -0.30" size="0.012"/>
          <geom name="left_foot" class="foot" pos="0 0 -0.30"/>
          <site name="left_foot" pos="0 0 -0.30" size="0.01"/>
        </body>
      </body>

      <body name="right_thigh" pos="0 -0.08 0">
        <joint name="right_hip" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.15" mass="0.5" diaginertia="0.0038 0.0038 0.0001"/>
        <geom name="right_thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.30" size="0.015"/>
        <body name="right_shin" pos="0 0 -0.30">
          <joint name="right_knee" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.15" mass="0.5" diaginertia="0.0038 0.0038 0.0001"/>
          <geom name="right_shin_visual" type="capsule" fromto="0 0 0 0 0 -0.30" size="0.012"/>
          <geom name="right_foot" class="foot" pos="0 0 -0.30"/>
          <site name="right_foot" pos="0 0 -0.30" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- Straight legs, feet touching the floor: hip height 0.30 + 0.30 + 0.01 m (knees singular). -->
    <key name="straight" qpos="0 0.61 0 0 0 0 0"/>
    <!-- Both feet under the hip at the walking height of section 9.3 (0.52 m), knees forward. -->
    <key name="crouch_52cm" qpos="0 0.52 0 -0.5548110329800713 1.1096220659601426 -0.5548110329800713 1.1096220659601426"/>
  </keyframe>
</mujoco>
