<!--
  The Katana 6M180 on a 0.16 m riser on the table, its eye-in-hand camera over the SIFT target.
  Keyframe "reference": the camera looks straight down at the target centre from 0.25 m, image x
  along world -y and image down along world -x (towards the robot), so the target appears upright
  (cMo has identity rotation). Derived in README.md.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="siftvs_scene_katana">
  <include file="katana_6m180.xml"/>
  <include file="environment.xml"/>

  <statistic center="0.2 0 -0.05" extent="1"/>

  <visual>
    <!-- extent 1 makes znear/zfar absolute: 10 mm to 20 m. -->
    <map znear="0.01" zfar="20"/>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="1024"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <worldbody>
    <!-- A view of the whole set-up, for documentation images (siftvs_render --camera overview). -->
    <camera name="overview" pos="0.85 -0.75 0.32" mode="targetbody" target="katana/motor2_lift" fovy="50"/>
    <body name="riser" childclass="environment">
      <geom name="riser" type="box" size="0.09 0.09 0.08" pos="0 0 -0.08" material="riser"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="reference" qpos="0 1.0319903 -1.3388040 1.2639825 0 0 0"
         ctrl="0 1.0319903 -1.3388040 1.2639825 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
