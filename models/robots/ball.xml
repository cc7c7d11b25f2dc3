<!--
  A 3D floating base for engine tests: one free body (qpos = position, unit quaternion w x y z;
  qvel = linear velocity, body-frame angular velocity), 1 kg solid sphere of radius 0.05 m
  (I = 2/5 m r^2), resting on the floor at qpos0. Site "contact" at the centre, size = radius.
-->
<mujoco model="ball">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>

  <worldbody>
    <light pos="0 -2 3" dir="0 1 -1"/>
    <geom name="floor" type="plane" size="5 5 0.1" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"
          rgba="0.8 0.85 0.8 1"/>
    <body name="ball" pos="0 0 0.05">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.001 0.001 0.001"/>
      <geom name="ball" type="sphere" size="0.05" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"
            rgba="0.8 0.3 0.2 1"/>
      <site name="contact" pos="0 0 0" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
