<!--
  The trotting quadruped of Zhang, Rong, Li, Chai, Li, "Control of the quadrupedal trotting based on
  virtual model", Robot 38(1), 2016 (the SCalf hydraulic platform), Table 1. See README.md for the
  numbers, the joint signs and the qpos order. Controller-side twin: models/mechanisms/quadruped_trot.hpp
  (eq 1: the same joints, the same signs; tests/simulation/quadruped_model_test.cpp checks them against
  MuJoCo).

  Body frame {O_b} = the torso body frame: origin at the torso's geometric centre = its centre of mass,
  x forward, y left, z up. Free base: qpos = (x, y, z, qw, qx, qy, qz, 12 joints), qvel = (world linear
  velocity, body-frame angular velocity, 12 joint rates): nq = 19, nv = 18.

  Per leg (FL, FR, HL, HR): a roll hip joint about x at (delta l, lambda w, -h) = (+-0.45, +-0.175, -0.1),
  the hip link a0 = 0.05 m straight down to the pitch hip joint (about y), the thigh a1 = 0.3 m to the
  pitch knee (about y), the shank a2 = 0.3 m to the foot point. All zero: legs straight down.
  A positive hinge angle is a right-handed turn about its axis (MuJoCo), exactly eq 1's signs:
  roll > 0 swings the foot toward +y, pitch > 0 swings it toward -x; knee > 0 bends the knee forward.

  Masses (Table 1): torso M = 100 kg, hip link m0 = 2 kg, thigh m1 = 4 kg, shank m2 = 4 kg (total 140 kg);
  each centre of mass at its link's geometric centre (the paper's assumption).
  Inertias (the paper gives none):
    torso: uniform box 2l x 2w x 2h = 0.9 x 0.35 x 0.2 m:
      I = M/12 (b^2 + c^2) = (1.354167, 7.083333, 7.770833) kg m^2 about x, y, z.
    links: slender rods of radius r = 0.03 m, I_across = m (3 r^2 + L^2) / 12 (the slender rod's
      m L^2 / 12 plus its radius' share), I_along = m r^2 / 2 (MuJoCo needs a positive axial inertia):
      hip link (2 kg, 0.05 m): (8.666667e-4, 8.666667e-4, 9e-4)
      thigh and shank (4 kg, 0.3 m): (0.0309, 0.0309, 0.0018)
  Contact: the foot spheres (radius 0.02 m, the size of the foot sites) and the floor collide, friction
  0.6 (Table 2); everything else is visual. Restitution 0.5 (Table 2) is a parameter of our ground contact.
  No MJCF actuators, damping, armature or joint limits: torques enter through qfrc_applied.
-->
<mujoco model="zhang_quadruped">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <default>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
    <default class="foot">
      <geom type="sphere" size="0.02" contype="1" conaffinity="1" friction="0.6 0.005 0.0001" rgba="0.2 0.2 0.2 1"/>
    </default>
  </default>

  <worldbody>
    <light pos="0 -3 4" dir="0 1 -1"/>
    <geom name="floor" type="plane" size="30 10 0.1" contype="1" conaffinity="1" friction="0.6 0.005 0.0001"
          rgba="0.8 0.85 0.8 1"/>

    <body name="torso" pos="0 0 0.62">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="100" diaginertia="1.354166666666667 7.083333333333333 7.770833333333333"/>
      <geom name="torso_visual" type="box" size="0.45 0.175 0.1"/>
      <site name="imu" pos="0 0 0" size="0.01"/>

      <body name="FL_hip" pos="0.45 0.175 -0.1">
        <joint name="FL_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 -0.025" mass="2" diaginertia="8.666666666666667e-4 8.666666666666667e-4 9e-4"/>
        <geom name="FL_hip_visual" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.03"/>
        <body name="FL_thigh" pos="0 0 -0.05">
          <joint name="FL_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
          <geom name="FL_thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.025"/>
          <body name="FL_shank" pos="0 0 -0.3">
            <joint name="FL_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
            <geom name="FL_shank_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02"/>
            <geom name="FL_foot" class="foot" pos="0 0 -0.3"/>
            <site name="FL_foot" pos="0 0 -0.3" size="0.02"/>
          </body>
        </body>
      </body>

      <body name="FR_hip" pos="0.45 -0.175 -0.1">
        <joint name="FR_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 -0.025" mass="2" diaginertia="8.666666666666667e-4 8.666666666666667e-4 9e-4"/>
        <geom name="FR_hip_visual" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.03"/>
        <body name="FR_thigh" pos="0 0 -0.05">
          <joint name="FR_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
          <geom name="FR_thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.025"/>
          <body name="FR_shank" pos="0 0 -0.3">
            <joint name="FR_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
            <geom name="FR_shank_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02"/>
            <geom name="FR_foot" class="foot" pos="0 0 -0.3"/>
            <site name="FR_foot" pos="0 0 -0.3" size="0.02"/>
          </body>
        </body>
      </body>

      <body name="HL_hip" pos="-0.45 0.175 -0.1">
        <joint name="HL_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 -0.025" mass="2" diaginertia="8.666666666666667e-4 8.666666666666667e-4 9e-4"/>
        <geom name="HL_hip_visual" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.03"/>
        <body name="HL_thigh" pos="0 0 -0.05">
          <joint name="HL_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
          <geom name="HL_thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.025"/>
          <body name="HL_shank" pos="0 0 -0.3">
            <joint name="HL_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
            <geom name="HL_shank_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02"/>
            <geom name="HL_foot" class="foot" pos="0 0 -0.3"/>
            <site name="HL_foot" pos="0 0 -0.3" size="0.02"/>
          </body>
        </body>
      </body>

      <body name="HR_hip" pos="-0.45 -0.175 -0.1">
        <joint name="HR_hip_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="0 0 -0.025" mass="2" diaginertia="8.666666666666667e-4 8.666666666666667e-4 9e-4"/>
        <geom name="HR_hip_visual" type="capsule" fromto="0 0 0 0 0 -0.05" size="0.03"/>
        <body name="HR_thigh" pos="0 0 -0.05">
          <joint name="HR_hip_pitch" type="hinge" axis="0 1 0"/>
          <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
          <geom name="HR_thigh_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.025"/>
          <body name="HR_shank" pos="0 0 -0.3">
            <joint name="HR_knee" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 -0.15" mass="4" diaginertia="0.0309 0.0309 0.0018"/>
            <geom name="HR_shank_visual" type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02"/>
            <geom name="HR_foot" class="foot" pos="0 0 -0.3"/>
            <site name="HR_foot" pos="0 0 -0.3" size="0.02"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <!-- Standing at the paper's h_d = 0.6 m (eq 21: torso centre 0.6 m above the foot centres), each foot
         under its roll hip joint, knees forward: hip pitch -acos(0.75), knee 2 acos(0.75); the foot
         spheres touch the floor (torso at 0.6 + 0.02 m). -->
    <key name="stand" qpos="0 0 0.62 1 0 0 0
                           0 -0.7227342478134157 1.4454684956268313
                           0 -0.7227342478134157 1.4454684956268313
                           0 -0.7227342478134157 1.4454684956268313
                           0 -0.7227342478134157 1.4454684956268313"/>
  </keyframe>
</mujoco>
