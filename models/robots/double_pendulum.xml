<!--
  Double pendulum for engine tests: two hinges about +y, links of 1 m and 1 kg (uniform thin rods:
  centre of mass at mid-length, I = m L^2 / 12 across). Contacts disabled; gravity on (tests may
  switch it off). qpos = (shoulder, elbow); zero hangs straight down, positive turns -z toward -x.
-->
<mujoco model="double_pendulum">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <default>
    <geom contype="0" conaffinity="0" rgba="0.7 0.7 0.75 1"/>
  </default>

  <worldbody>
    <light pos="0 -3 3" dir="0 1 -1"/>
    <body name="upper_link" pos="0 0 0">
      <joint name="shoulder" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 -0.5" mass="1" diaginertia="0.0833333333333333 0.0833333333333333 0.0002"/>
      <geom name="upper_visual" type="capsule" fromto="0 0 0 0 0 -1" size="0.02"/>
      <body name="lower_link" pos="0 0 -1">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 -0.5" mass="1" diaginertia="0.0833333333333333 0.0833333333333333 0.0002"/>
        <geom name="lower_visual" type="capsule" fromto="0 0 0 0 0 -1" size="0.02"/>
        <site name="tip" pos="0 0 -1" size="0.02"/>
      </body>
    </body>
  </worldbody>
</mujoco>
