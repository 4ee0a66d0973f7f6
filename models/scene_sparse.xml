<!--
  A sparse scene, as a real camera sees a small object on a desk: one 14 x 10.5 x 4 cm textured package
  on a plain table, nothing else textured, seen by the free-flying 640x480 camera (fx = fy = 502.3 px,
  fovy 51.0771 deg, as the poster and tabletop scenes) from 0.45 m above the package's top.
  In the reference view the package's top covers about 157 x 117 px, 6 % of the image: the few hundred
  keypoints a real desk gives, not the poster's thousands.

  The package's top face is the scene's target (body and geom "target", 2d texture "target", the
  conventions of environment.xml); its sides carry the tabletop's goal box texture.
  Keyframe "reference": 0.45 m straight above the target's centre, fronto-parallel.

  World: the table top is the plane z = 0; the target's face is at z = 0.04.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="siftvs_scene_sparse">
  <compiler angle="radian" autolimits="true"/>

  <statistic center="0 0 0.2" extent="1.0"/>

  <visual>
    <map znear="0.01" zfar="20"/>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="1024"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.55 0.68 0.85" rgb2="0.12 0.14 0.18"
             width="256" height="256"/>
    <material name="floor" rgba="0.30 0.31 0.33 1" specular="0" shininess="0" reflectance="0"/>
    <!-- a plain table: nothing on it to match but the package -->
    <material name="table" rgba="0.62 0.52 0.40 1" specular="0" shininess="0" reflectance="0"/>
    <!-- white and matte: MuJoCo multiplies the texture by rgba; no highlight moves with the camera -->
    <texture name="target" type="2d" file="assets/tabletop/goal_top.png"/>
    <material name="target" texture="target" texrepeat="1 1" texuniform="false" rgba="1 1 1 1"
              specular="0" shininess="0" reflectance="0"/>
    <texture name="package" type="cube" file="assets/tabletop/goal_box.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <material name="package" texture="package" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <default class="object">
      <geom contype="0" conaffinity="0" group="0"/>
    </default>
  </default>

  <worldbody>
    <light name="key" directional="true" pos="0.6 0.4 3" dir="-0.2 -0.1 -1" diffuse="0.45 0.45 0.45"
           specular="0 0 0" castshadow="false"/>
    <geom name="floor" class="object" type="plane" size="4 4 0.05" pos="0 0 -0.75" material="floor"/>
    <geom name="table" class="object" type="box" size="0.8 0.6 0.02" pos="0 0 -0.02" material="table"/>

    <!-- the package; its top face is the target (a 2 mm card on it, face at z = 0.04) -->
    <geom name="package" class="object" type="box" size="0.07 0.0525 0.019" pos="0 0 0.019" material="package"/>
    <body name="target" pos="0 0 0.04">
      <geom name="target" class="object" type="box" size="0.07 0.0525 0.001" pos="0 0 -0.001" material="target"/>
    </body>

    <body name="free_camera" mocap="true" pos="0 0 0.49" quat="0 1 0 0">
      <camera name="free_camera" quat="0 1 0 0" fovy="51.0771"/>
      <site name="free_camera" size="0.004" group="4"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="reference" mpos="0 0 0.49" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
