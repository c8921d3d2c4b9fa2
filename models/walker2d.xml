<!-- treward Walker2d: a planar biped authored for treward from the published Walker2d-v4
     facts (docs/tasks.md). Local coordinates, angles in degrees. The left foot has a higher
     sliding friction (1.9) than the right foot (0.9), as in the v4 task. -->
<mujoco model="walker2d">
  <compiler angle="degree" coordinate="local" inertiafromgeom="true"/>
  <option timestep="0.002" integrator="RK4"/>

  <default>
    <joint limited="true" armature="0.01" damping="0.1"/>
    <geom contype="1" conaffinity="0" condim="3" density="1000" friction="0.7 0.1 0.1"/>
  </default>

  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 0" size="40 40 40" condim="3"
          conaffinity="1" rgba="0.8 0.9 0.8 1"/>

    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" pos="0 0 -1.25" axis="1 0 0"
             limited="false" armature="0" damping="0"/>
      <joint name="rootz" type="slide" pos="0 0 -1.25" axis="0 0 1" ref="1.25"
             limited="false" armature="0" damping="0"/>
      <joint name="rooty" type="hinge" pos="0 0 0" axis="0 1 0"
             limited="false" armature="0" damping="0"/>
      <geom name="torso_geom" type="capsule" size="0.05 0.2" friction="0.9"/>

      <!-- right leg -->
      <body name="thigh" pos="0 0 -0.2">
        <joint name="thigh_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_geom" type="capsule" pos="0 0 -0.225" size="0.05 0.225" friction="0.9"/>
        <body name="leg" pos="0 0 -0.7">
          <joint name="leg_joint" type="hinge" pos="0 0 0.25" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_geom" type="capsule" size="0.04 0.25" friction="0.9"/>
          <body name="foot" pos="0.2 0 -0.35">
            <joint name="foot_joint" type="hinge" pos="-0.2 0 0.1" axis="0 -1 0" range="-45 45"/>
            <geom name="foot_geom" type="capsule" pos="-0.1 0 0.1" axisangle="0 1 0 -90"
                  size="0.06 0.1" friction="0.9"/>
          </body>
        </body>
      </body>

      <!-- left leg (same geometry, higher foot friction) -->
      <body name="thigh_left" pos="0 0 -0.2">
        <joint name="thigh_left_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="-150 0"/>
        <geom name="thigh_left_geom" type="capsule" pos="0 0 -0.225" size="0.05 0.225"
              friction="0.9" rgba="0.7 0.3 0.6 1"/>
        <body name="leg_left" pos="0 0 -0.7">
          <joint name="leg_left_joint" type="hinge" pos="0 0 0.25" axis="0 -1 0" range="-150 0"/>
          <geom name="leg_left_geom" type="capsule" size="0.04 0.25" friction="0.9"
                rgba="0.7 0.3 0.6 1"/>
          <body name="foot_left" pos="0.2 0 -0.35">
            <joint name="foot_left_joint" type="hinge" pos="-0.2 0 0.1" axis="0 -1 0"
                   range="-45 45"/>
            <geom name="foot_left_geom" type="capsule" pos="-0.1 0 0.1" axisangle="0 1 0 -90"
                  size="0.06 0.1" friction="1.9" rgba="0.7 0.3 0.6 1"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor joint="thigh_joint" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="leg_joint" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="foot_joint" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="thigh_left_joint" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="leg_left_joint" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
    <motor joint="foot_left_joint" gear="100" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
