<!--
  A three-link planar arm on a fixed pedestal, pressing its fingertip on the floor (a table top at
  z = 0): a robot vmc does not otherwise use, for `vmc sim --model robot.xml --controller controller.toml`.

  Hinges about +y: a positive angle turns +x toward -z (the arm points down). At qpos = 0 the arm
  points along +x from the shoulder at (0, 0, 0.5) m. Links 0.35, 0.30, 0.20 m; masses 1.2, 0.8,
  0.3 kg at the links' midpoints, where the sites *_com are (the controller's gravity forces act
  there). The fingertip is a 1 cm sphere: the contact point and its switch.
  No actuators, damping or armature: joint torques enter through qfrc_applied.
-->
<mujoco model="arm_press">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <geom contype="0" conaffinity="0" rgba="0.6 0.65 0.75 1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="2 1 0.1" contype="1" conaffinity="1" rgba="0.85 0.85 0.8 1"/>
    <geom name="pedestal" type="cylinder" fromto="0 0 0 0 0 0.5" size="0.04"/>
    <body name="upper_arm" pos="0 0 0.5">
      <joint name="shoulder" type="hinge" axis="0 1 0"/>
      <inertial pos="0.175 0 0" mass="1.2" diaginertia="0.0002 0.0125 0.0125"/>
      <geom type="capsule" fromto="0 0 0 0.35 0 0" size="0.025"/>
      <site name="upper_arm_com" pos="0.175 0 0" size="0.005"/>
      <body name="forearm" pos="0.35 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <inertial pos="0.15 0 0" mass="0.8" diaginertia="0.0001 0.006 0.006"/>
        <geom type="capsule" fromto="0 0 0 0.30 0 0" size="0.02"/>
        <site name="forearm_com" pos="0.15 0 0" size="0.005"/>
        <body name="hand" pos="0.30 0 0">
          <joint name="wrist" type="hinge" axis="0 1 0"/>
          <inertial pos="0.10 0 0" mass="0.3" diaginertia="0.00002 0.001 0.001"/>
          <geom type="capsule" fromto="0 0 0 0.19 0 0" size="0.015"/>
          <site name="hand_com" pos="0.10 0 0" size="0.005"/>
          <geom name="fingertip" type="sphere" pos="0.20 0 0" size="0.01" contype="1" conaffinity="1" rgba="0.2 0.2 0.2 1"/>
          <site name="fingertip" pos="0.20 0 0" size="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  <keyframe>
    <!-- Elbow and wrist bent: the fingertip at about (0.57, 0.21) m, pointing down. -->
    <key name="ready" qpos="-0.3 1.0 0.85"/>
  </keyframe>
</mujoco>
