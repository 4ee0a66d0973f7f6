<!--
  A tabletop of ten distinct daily-life objects with relief: packages, a block, a book, two cans, a mug
  with its handle and a jar, 3 to 28 cm tall, on a plain table, seen by a free-flying (mocap) 640x480
  camera with fx = fy = 502.3 px (fovy 51.0771 deg, as the poster scene). Every object has its own
  texture (scripts/make_object_textures.py: one seed and style each, no two alike); a box or cylinder
  is textured by a cube texture cut from one image (gridsize 2 3, gridlayout RLUDFB), so its faces differ too.

  The goal object is the flat 24 x 18 x 6 cm package at the centre; its top face is the scene's target
  (body and geom "target", 2d texture "target", conventions of environment.xml and the poster scene).
  Keyframe "reference": 0.50 m straight above the target's centre, fronto-parallel, image x along the
  target's x: the goal fills about a third of the image width, the other objects stand around it, the
  tall ones nearer the camera (the tall box's top is 0.28 m from the camera, the table 0.56 m).

  World: the table top is the plane z = 0; the target's face is at z = 0.06.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="siftvs_scene_tabletop">
  <compiler angle="radian" autolimits="true"/>

  <statistic center="0 0 0.2" extent="1.2"/>

  <visual>
    <map znear="0.01" zfar="20"/>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="1024"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.55 0.68 0.85" rgb2="0.12 0.14 0.18"
             width="256" height="256"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.32 0.33 0.35" rgb2="0.26 0.27 0.29"
             width="256" height="256"/>
    <material name="floor" texture="floor" texrepeat="6 6" texuniform="true" reflectance="0"/>
    <!-- a plain table: nothing on it to match but the objects -->
    <material name="table" rgba="0.62 0.52 0.40 1" specular="0" shininess="0" reflectance="0"/>

    <!-- white and matte: MuJoCo multiplies the texture by rgba; no highlight moves with the camera -->
    <texture name="target" type="2d" file="assets/tabletop/goal_top.png"/>
    <material name="target" texture="target" texrepeat="1 1" texuniform="false" rgba="1 1 1 1"
              specular="0" shininess="0" reflectance="0"/>
    <texture name="goal_box" type="cube" file="assets/tabletop/goal_box.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="tall_box" type="cube" file="assets/tabletop/tall_box.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="tea_box" type="cube" file="assets/tabletop/tea_box.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="block" type="cube" file="assets/tabletop/block.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="book" type="cube" file="assets/tabletop/book.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="can_red" type="cube" file="assets/tabletop/can_red.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="can_green" type="cube" file="assets/tabletop/can_green.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="mug" type="cube" file="assets/tabletop/mug.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="jar" type="cube" file="assets/tabletop/jar.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <material name="goal_box" texture="goal_box" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="tall_box" texture="tall_box" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="tea_box" texture="tea_box" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="block" texture="block" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="book" texture="book" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="can_red" texture="can_red" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="can_green" texture="can_green" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="mug" texture="mug" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="jar" texture="jar" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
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
    <geom name="table" class="object" type="box" size="0.6 0.45 0.02" pos="0 0 -0.02" material="table"/>

    <!-- the goal: a flat package; its top face is the target (a 2 mm card on it, face at z = 0.06) -->
    <geom name="goal_box" class="object" type="box" size="0.12 0.09 0.029" pos="0 0 0.029" material="goal_box"/>
    <body name="target" pos="0 0 0.06">
      <geom name="target" class="object" type="box" size="0.12 0.09 0.001" pos="0 0 -0.001" material="target"/>
    </body>

    <!-- the others: relief of 3 to 28 cm, each its own texture -->
    <geom name="tall_box" class="object" type="box" size="0.04 0.03 0.14" pos="-0.24 0.13 0.14" euler="0 0 0.35"
          material="tall_box"/>
    <geom name="tea_box" class="object" type="box" size="0.065 0.035 0.035" pos="0.02 -0.19 0.035" euler="0 0 -0.3"
          material="tea_box"/>
    <geom name="block" class="object" type="box" size="0.05 0.05 0.09" pos="-0.27 -0.12 0.09" euler="0 0 0.7"
          material="block"/>
    <geom name="book" class="object" type="box" size="0.105 0.075 0.015" pos="0.06 0.2 0.015" euler="0 0 0.25"
          material="book"/>
    <geom name="can_red" class="object" type="cylinder" size="0.033 0.06" pos="0.21 0.09 0.06" material="can_red"/>
    <geom name="can_green" class="object" type="cylinder" size="0.033 0.0575" pos="0.27 -0.03 0.0575"
          material="can_green"/>
    <body name="mug" pos="0.19 -0.17 0">
      <geom name="mug" class="object" type="cylinder" size="0.042 0.0475" pos="0 0 0.0475" material="mug"/>
      <geom name="mug_handle" class="object" type="box" size="0.014 0.008 0.03" pos="0.054 0 0.05" material="mug"/>
    </body>
    <geom name="jar" class="object" type="cylinder" size="0.05 0.07" pos="0.33 0.2 0.07" material="jar"/>

    <body name="free_camera" mocap="true" pos="0 0 0.56" quat="0 1 0 0">
      <camera name="free_camera" quat="0 1 0 0" fovy="51.0771"/>
      <site name="free_camera" size="0.004" group="4"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="reference" mpos="0 0 0.56" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
