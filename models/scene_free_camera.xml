<!--
  A free-flying (mocap) camera over the SIFT target, for 6DOF servoing without arm dynamics.
  The mocap body "free_camera" is the camera frame in the vision convention (x right, y down,
  z forward); the MuJoCo camera inside it is turned 180 deg about x because MuJoCo cameras look
  along -z with y up. Keyframe "reference": the same view as the Katana scene's reference, 0.25 m
  straight above the target centre.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="siftvs_scene_free_camera">
  <include file="environment.xml"/>

  <statistic center="0.2 0 -0.05" extent="1"/>

  <visual>
    <map znear="0.01" zfar="20"/>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="1024"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <worldbody>
    <body name="free_camera" mocap="true" pos="0.28 0 0.092" quat="0 0.7071068 -0.7071068 0">
      <camera name="free_camera" quat="0 1 0 0" fovy="45"/>
      <site name="free_camera" size="0.004" group="4"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="reference" mpos="0.28 0 0.092" mquat="0 0.7071068 -0.7071068 0"/>
  </keyframe>
</mujoco>
