<!-- Gym Hopper (v2/v3/v4) authored for codelevel from envs.md §A.1, in local coordinates.
     Local values are the doubles that MuJoCo's conversion of Gym's global-coordinate file yields
     (e.g. 0.35 - 1.05 = -0.7000000000000001), so the compiled model is bit-identical to Gym's:
     the zero-action Hopper rollout is chaotic enough to amplify a last-bit difference to 1e-4.
     Element order follows the Gym model: it fixes contact and constraint order. -->
<mujoco model="hopper">
  <compiler angle="degree" inertiafromgeom="true"/>
  <option timestep="0.002" integrator="RK4"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom contype="1" conaffinity="1" condim="1" margin="0.001" solref="0.02 1" solimp="0.8 0.8 0.01"/>
    <motor ctrllimited="true" ctrlrange="-0.4 0.4"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" pos="0 0 0" size="20 20 0.125" contype="1" conaffinity="1" condim="3"/>
    <body name="torso" pos="0 0 1.25">
      <joint name="rootx" type="slide" axis="1 0 0" pos="0 0 -1.25" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" pos="0 0 -1.25" ref="1.25" limited="false" armature="0" damping="0" stiffness="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" pos="0 0 0" limited="false" armature="0" damping="0" stiffness="0"/>
      <geom name="torso_geom" type="capsule" fromto="0 0 0.19999999999999996 0 0 -0.19999999999999996" size="0.05" friction="0.9"/>
      <body name="thigh" pos="0 0 -0.19999999999999996">
        <joint name="thigh_joint" type="hinge" axis="0 -1 0" pos="0 0 0" range="-150 0"/>
        <geom name="thigh_geom" type="capsule" fromto="0 0 -5.551115123125783e-17 0 0 -0.4500000000000001" size="0.05" friction="0.9"/>
        <body name="leg" pos="0 0 -0.7000000000000001">
          <joint name="leg_joint" type="hinge" axis="0 -1 0" pos="0 0 0.25" range="-150 0"/>
          <geom name="leg_geom" type="capsule" fromto="0 0 0.25 0 0 -0.25" size="0.04" friction="0.9"/>
          <body name="foot" pos="0.13 0 -0.35">
            <joint name="foot_joint" type="hinge" axis="0 -1 0" pos="-0.13 0 0.1" range="-45 45"/>
            <geom name="foot_geom" type="capsule" fromto="-0.26 0 0.1 0.13 0 0.1" size="0.06" friction="2.0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="thigh_joint" joint="thigh_joint" gear="200" ctrllimited="true" ctrlrange="-1.0 1.0"/>
    <motor name="leg_joint" joint="leg_joint" gear="200" ctrllimited="true" ctrlrange="-1.0 1.0"/>
    <motor name="foot_joint" joint="foot_joint" gear="200" ctrllimited="true" ctrlrange="-1.0 1.0"/>
  </actuator>
</mujoco>
