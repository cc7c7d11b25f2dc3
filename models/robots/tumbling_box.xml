<!--
  A free rigid body with clearly distinct principal inertias, for torque-free tumbling tests
  (energy and angular momentum conservation, the unstable intermediate axis). 2 kg box of
  0.4 x 0.2 x 0.1 m: I = m/12 (b^2 + c^2) = (0.00833, 0.02833, 0.03333) kg m^2 about x, y, z; y is the
  intermediate axis. No gravity, no contacts. qpos = position, unit quaternion (w x y z).
-->
<mujoco model="tumbling_box">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 0">
    <flag contact="disable"/>
  </option>

  <worldbody>
    <light pos="0 -2 3" dir="0 1 -1"/>
    <body name="box" pos="0 0 0">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.00833333333333333 0.0283333333333333 0.0333333333333333"/>
      <geom name="box_visual" type="box" size="0.2 0.1 0.05" contype="0" conaffinity="0" rgba="0.3 0.5 0.8 1"/>
      <site name="com" pos="0 0 0" size="0.01"/>
    </body>
  </worldbody>
</mujoco>
