<!--
  The tabletop's second arrangement, kept aside while the first (scene_tabletop.xml) was tuned: other objects,
  textures and layout. The goal is a flat 22 x 16 x 3.5 cm box (a book in its slipcase) turned 20 deg on the
  table, its top face the target; around it a cereal box standing 27 cm tall, a can, a tin, a mug with its
  handle, a small box, a jar, a block and a catalogue lying flat: relief of 2.2 to 27 cm. The same free 640x480
  camera (fx = fy = 502.3 px); keyframe "reference" 0.50 m straight above the target's centre, fronto-parallel.
  Textures from scripts/make_object_textures.py (b_*), one each. World: the table top is the plane z = 0.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="siftvs_scene_tabletop_b">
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
    <!-- a plain table, lighter than the first arrangement's -->
    <material name="table" rgba="0.70 0.66 0.58 1" specular="0" shininess="0" reflectance="0"/>

    <texture name="target" type="2d" file="assets/tabletop/b_goal_top.png"/>
    <material name="target" texture="target" texrepeat="1 1" texuniform="false" rgba="1 1 1 1"
              specular="0" shininess="0" reflectance="0"/>
    <texture name="b_goal_box" type="cube" file="assets/tabletop/b_goal_box.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_cereal" type="cube" file="assets/tabletop/b_cereal.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_can" type="cube" file="assets/tabletop/b_can.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_tin" type="cube" file="assets/tabletop/b_tin.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_mug" type="cube" file="assets/tabletop/b_mug.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_box" type="cube" file="assets/tabletop/b_box.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_jar" type="cube" file="assets/tabletop/b_jar.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_block" type="cube" file="assets/tabletop/b_block.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <texture name="b_magazine" type="cube" file="assets/tabletop/b_magazine.png" gridsize="2 3" gridlayout="RLUDFB"/>
    <material name="b_goal_box" texture="b_goal_box" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_cereal" texture="b_cereal" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_can" texture="b_can" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_tin" texture="b_tin" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_mug" texture="b_mug" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_box" texture="b_box" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_jar" texture="b_jar" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_block" texture="b_block" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
    <material name="b_magazine" texture="b_magazine" rgba="1 1 1 1" specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <default class="object">
      <geom contype="0" conaffinity="0" group="0"/>
    </default>
  </default>

  <worldbody>
    <light name="key" directional="true" pos="-0.5 0.3 3" dir="0.15 -0.1 -1" diffuse="0.45 0.45 0.45"
           specular="0 0 0" castshadow="false"/>
    <geom name="floor" class="object" type="plane" size="4 4 0.05" pos="0 0 -0.75" material="floor"/>
    <geom name="table" class="object" type="box" size="0.6 0.45 0.02" pos="0 0 -0.02" material="table"/>

    <!-- the goal, turned 0.35 rad; its top face is the target (a 2 mm card on it, face at z = 0.035) -->
    <body name="goal" pos="0 0 0" euler="0 0 0.35">
      <geom name="b_goal_box" class="object" type="box" size="0.11 0.08 0.0165" pos="0 0 0.0165" material="b_goal_box"/>
      <body name="target" pos="0 0 0.035">
        <geom name="target" class="object" type="box" size="0.11 0.08 0.001" pos="0 0 -0.001" material="target"/>
      </body>
    </body>

    <geom name="b_cereal" class="object" type="box" size="0.035 0.095 0.135" pos="0.24 0.1 0.135" euler="0 0 -0.4"
          material="b_cereal"/>
    <geom name="b_can" class="object" type="cylinder" size="0.033 0.06" pos="-0.19 0.15 0.06" material="b_can"/>
    <geom name="b_tin" class="object" type="cylinder" size="0.05 0.035" pos="0.03 -0.22 0.035" material="b_tin"/>
    <body name="b_mug" pos="-0.17 -0.15 0">
      <geom name="b_mug" class="object" type="cylinder" size="0.04 0.05" pos="0 0 0.05" material="b_mug"/>
      <geom name="b_mug_handle" class="object" type="box" size="0.014 0.008 0.03" pos="0.052 0 0.05" material="b_mug"/>
    </body>
    <geom name="b_box" class="object" type="box" size="0.05 0.03 0.045" pos="0.25 -0.16 0.045" euler="0 0 0.6"
          material="b_box"/>
    <geom name="b_jar" class="object" type="cylinder" size="0.045 0.08" pos="-0.02 0.22 0.08" material="b_jar"/>
    <geom name="b_block" class="object" type="box" size="0.04 0.04 0.06" pos="0.12 0.27 0.06" euler="0 0 0.2"
          material="b_block"/>
    <geom name="b_magazine" class="object" type="box" size="0.09 0.13 0.011" pos="-0.34 0.0 0.011" euler="0 0 0.15"
          material="b_magazine"/>

    <body name="free_camera" mocap="true" pos="0 0 0.535" quat="0 1 0 0">
      <camera name="free_camera" quat="0 1 0 0" fovy="51.0771"/>
      <site name="free_camera" size="0.004" group="4"/>
    </body>
  </worldbody>

  <keyframe>
    <key name="reference" mpos="0 0 0.535" mquat="0 1 0 0"/>
  </keyframe>
</mujoco>
