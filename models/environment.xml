<!--
  Shared environment of the siftvs scenes: floor, table, a light and the textured planar target.
  World frame: the Katana base frame (origin at the bottom of the robot base, z up); the table top is
  0.16 m below it, so the Katana scene puts the robot on a 0.16 m riser and the free-camera scene
  simply has no robot.
  Target frame "target" (body): origin at the centre of the textured face, z along the face normal
  (up). Its x and y follow the texture's columns and rows upwards, so a camera looking down it with
  image x along target x and image up along target y sees the texture upright and unmirrored.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="siftvs_environment">
  <compiler angle="radian" autolimits="true"/>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.55 0.68 0.85" rgb2="0.12 0.14 0.18"
             width="256" height="256"/>
    <texture name="floor" type="2d" builtin="checker" rgb1="0.32 0.33 0.35" rgb2="0.26 0.27 0.29"
             width="256" height="256"/>
    <texture name="target" type="2d" file="assets/target_texture.png"/>
    <material name="floor" texture="floor" texrepeat="6 6" texuniform="true" reflectance="0.1"/>
    <material name="table" rgba="0.42 0.33 0.24 1" specular="0.1" shininess="0.1"/>
    <material name="riser" rgba="0.25 0.25 0.27 1" specular="0.1"/>
    <!-- rgba must stay white: MuJoCo multiplies the texture by it. specular 0 keeps highlights, which
         move with the camera, off the features. -->
    <material name="target" texture="target" texrepeat="1 1" texuniform="false" rgba="1 1 1 1"
              specular="0" shininess="0" reflectance="0"/>
  </asset>

  <default>
    <default class="environment">
      <!-- Static geometry: contype 0 / conaffinity 1 collides with the robot (contype 1) only. -->
      <geom contype="0" conaffinity="1" group="0" condim="3" friction="0.8 0.01 0.001"/>
    </default>
  </default>

  <worldbody>
    <light name="key" directional="true" pos="0.6 0.4 2" dir="-0.25 -0.15 -1" diffuse="0.35 0.35 0.35"
           specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="floor" class="environment" type="plane" size="3 3 0.05" pos="0 0 -0.86" material="floor"/>
    <body name="table" childclass="environment" pos="0.2 0 -0.18">
      <geom name="table_top" type="box" size="0.45 0.45 0.02" material="table"/>
      <geom type="box" size="0.02 0.02 0.33" pos="0.41 0.41 -0.35" material="table"/>
      <geom type="box" size="0.02 0.02 0.33" pos="-0.41 0.41 -0.35" material="table"/>
      <geom type="box" size="0.02 0.02 0.33" pos="0.41 -0.41 -0.35" material="table"/>
      <geom type="box" size="0.02 0.02 0.33" pos="-0.41 -0.41 -0.35" material="table"/>
    </body>
    <!-- The target: a 0.30 m x 0.30 m, 2 mm thick card lying on the table, centred at (0.28, 0).
         Rotated -90 deg about z so that it appears upright in the reference views, whose image x
         points along world -y and image up along world +x. -->
    <body name="target" pos="0.28 0 -0.158" quat="0.7071068 0 0 -0.7071068">
      <geom name="target" class="environment" type="box" size="0.15 0.15 0.001" pos="0 0 -0.001"
            material="target"/>
    </body>
  </worldbody>
</mujoco>
