<!--
  Neuronics Katana 6M180 (5 arm joints + 1 gripper motor) with an eye-in-hand camera.

  Built from primitives with the published kinematics, joint limits and inertials (see README.md
  for the derivation and sources); no URDF or mesh file of the GPL katana_driver is used.
  Frames: every body frame is parallel to the robot base frame at q = 0, when the arm is stretched
  horizontally along +x; z is up and the origin is the bottom of the base.
  Requires MuJoCo 2.2.2 or later.
-->
<mujoco model="katana_6m180">
  <compiler angle="radian" autolimits="true"/>

  <option integrator="implicit" timestep="0.001"/>

  <custom>
    <!-- Joint speed limits of J1..J5 in rad/s (URDF velocity limits); MJCF 2.2 has no such field,
         siftvs::sim::KatanaArm reads them from here. -->
    <numeric name="katana/velocity_limit" data="2.208932 1.190799 1.190799 2.208932 2.208932"/>
  </custom>

  <asset>
    <material name="katana/grey" rgba="0.62 0.64 0.66 1" specular="0.3" shininess="0.3"/>
    <material name="katana/dark" rgba="0.15 0.15 0.17 1" specular="0.2" shininess="0.2"/>
    <material name="katana/blue" rgba="0.16 0.32 0.62 1" specular="0.3" shininess="0.4"/>
  </asset>

  <default>
    <default class="katana">
      <joint axis="0 0 1"/>
            <default class="visual">
        <geom contype="0" conaffinity="0" group="2" density="0" material="katana/grey"/>
      </default>
      <default class="collision">
        <!-- contype 1 / conaffinity 0: the arm touches the environment (conaffinity 1), never itself. -->
        <geom contype="1" conaffinity="0" group="3" density="0" condim="3" friction="0.8 0.01 0.001"/>
      </default>
      <!-- Servos: each arm joint has a position actuator (kp) and a velocity actuator (kv) on the same
           joint, i.e. a PD servo with velocity feed-forward (MuJoCo 2.2 <position> has no kv). kp and kv
           make the joint critically damped at about 150 rad/s for the reference-pose inertia (armature
           included). forcerange holds the arm against gravity with 0.5 kg at the tool (reference
           section 9) with a 1.5x margin; the joint damping is a small passive friction. A default class
           holds one actuator, so each velocity servo has its own child class. -->
      <default class="pan">
        <joint armature="0.05" damping="0.5" range="-3.025528 2.891097"/>
        <position kp="3000" forcerange="-10 10" ctrlrange="-3.025528 2.891097"/>
        <default class="pan_velocity">
          <velocity kv="40" forcerange="-10 10" ctrlrange="-2.208932 2.208932"/>
        </default>
      </default>
      <default class="shoulder">
        <joint armature="0.05" damping="0.5" range="-0.135228 2.168572"/>
        <position kp="3600" forcerange="-15 15" ctrlrange="-0.135228 2.168572"/>
        <default class="shoulder_velocity">
          <velocity kv="48" forcerange="-15 15" ctrlrange="-1.190799 1.190799"/>
        </default>
      </default>
      <default class="elbow">
        <joint armature="0.03" damping="0.3" range="-2.221804 2.054223"/>
        <position kp="1800" forcerange="-8 8" ctrlrange="-2.221804 2.054223"/>
        <default class="elbow_velocity">
          <velocity kv="23" forcerange="-8 8" ctrlrange="-1.190799 1.190799"/>
        </default>
      </default>
      <default class="wrist_pitch">
        <joint armature="0.02" damping="0.2" range="-2.033309 1.876133"/>
        <position kp="800" forcerange="-4 4" ctrlrange="-2.033309 1.876133"/>
        <default class="wrist_pitch_velocity">
          <velocity kv="10" forcerange="-4 4" ctrlrange="-2.208932 2.208932"/>
        </default>
      </default>
      <default class="wrist_roll">
        <joint armature="0.01" damping="0.05" range="-2.993240 2.870985"/>
        <position kp="230" forcerange="-1.5 1.5" ctrlrange="-2.993240 2.870985"/>
        <default class="wrist_roll_velocity">
          <velocity kv="3" forcerange="-1.5 1.5" ctrlrange="-2.208932 2.208932"/>
        </default>
      </default>
      <default class="finger">
        <!-- One position servo; the finger joint damping gives the gripper its slow (about 1 s) close. -->
        <joint armature="0.002" damping="0.4" range="-0.44 0.30"/>
        <position kp="20" forcerange="-0.5 0.5" ctrlrange="-0.44 0.30"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="katana/base" childclass="katana">
      <inertial pos="-0.000327 0.000908 0.058457" mass="1.4047991"
                fullinertia="3.000703e-3 2.974822e-3 1.434739e-3 8.64e-7 -1.1312e-5 3.6294e-5"/>
      <geom class="visual" type="cylinder" size="0.06 0.023" pos="0 0 0.023" material="katana/dark"/>
      <geom class="visual" type="cylinder" size="0.041 0.046" pos="0 0 0.092"/>
      <geom class="collision" type="cylinder" size="0.06 0.069" pos="0 0 0.069"/>

      <body name="katana/motor1_pan" pos="0 0 0.2015">
        <inertial pos="-0.0004 -0.0013 -0.0168" mass="0.7479330"
                  fullinertia="1.737e-3 9.988e-4 1.349e-3 4.2e-7 6.5e-7 1.611e-5"/>
        <joint name="katana/motor1_pan" class="pan"/>
        <geom class="visual" type="box" size="0.046 0.0675 0.0575" pos="0 0 -0.0115" material="katana/blue"/>
        <geom class="collision" type="box" size="0.046 0.0675 0.0575" pos="0 0 -0.0115"/>

        <body name="katana/motor2_lift">
          <inertial pos="0.0924 0.0053 0.0002" mass="0.8017494"
                    fullinertia="4.783e-4 4.315e-3 4.625e-3 8.117e-5 3.96e-6 3.3e-7"/>
          <joint name="katana/motor2_lift" class="shoulder" axis="0 -1 0"/>
          <geom class="visual" type="cylinder" size="0.04 0.047" quat="0.7071068 0.7071068 0 0" material="katana/dark"/>
          <geom class="visual" type="box" size="0.069 0.017 0.017" pos="0.094 0 0"/>
          <geom class="visual" type="cylinder" size="0.025 0.036" pos="0.095 0.036 0" quat="0.7071068 0.7071068 0 0" material="katana/dark"/>
          <geom class="collision" type="capsule" size="0.035" fromto="0.02 0 0 0.17 0 0"/>

          <body name="katana/motor3_lift" pos="0.19 0 0">
            <inertial pos="0.0580 0.0090 -0.0002" mass="0.7924166"
                      fullinertia="1.156e-3 2.306e-3 3.129e-3 1.129e-4 -4.40e-6 -3.6e-8"/>
            <joint name="katana/motor3_lift" class="elbow" axis="0 -1 0"/>
            <geom class="visual" type="cylinder" size="0.038 0.05" quat="0.7071068 0.7071068 0 0" material="katana/dark"/>
            <geom class="visual" type="box" size="0.059 0.04 0.038" pos="0.021 0.018 0" material="katana/blue"/>
            <geom class="visual" type="box" size="0.03 0.019 0.019" pos="0.11 0 0"/>
            <geom class="collision" type="box" size="0.059 0.04 0.038" pos="0.021 0.018 0"/>
            <geom class="collision" type="capsule" size="0.022" fromto="0.08 0 0 0.13 0 0"/>

            <body name="katana/motor4_lift" pos="0.139 0 0">
              <inertial pos="0.0504 0.0058 0.0000" mass="0.6914932"
                        fullinertia="7.660e-4 1.504e-3 1.887e-3 4.526e-5 -1.21e-6 1.47e-7"/>
              <joint name="katana/motor4_lift" class="wrist_pitch" axis="0 1 0"/>
              <geom class="visual" type="box" size="0.048 0.075 0.038" pos="0.01 0.019 0" material="katana/blue"/>
              <geom class="visual" type="cylinder" size="0.03 0.03225" pos="0.09025 0 0" quat="0.7071068 0 0.7071068 0"/>
              <geom class="collision" type="box" size="0.048 0.075 0.038" pos="0.01 0.019 0"/>
              <geom class="collision" type="cylinder" size="0.03 0.03225" pos="0.09025 0 0" quat="0.7071068 0 0.7071068 0"/>

              <body name="katana/motor5_wrist_roll" pos="0.1523 0 0">
                <inertial pos="0.0017 0.0000 0.0031" mass="0.2562256"
                          fullinertia="9.352e-5 1.321e-4 1.205e-4 -1.24e-7 1.089e-6 -1.5e-8"/>
                <joint name="katana/motor5_wrist_roll" class="wrist_roll" axis="-1 0 0"/>
                <geom class="visual" type="cylinder" size="0.03 0.033" pos="0.003 0 0" quat="0.7071068 0 0.7071068 0" material="katana/dark"/>
                <geom class="collision" type="cylinder" size="0.03 0.033" pos="0.003 0 0" quat="0.7071068 0 0.7071068 0"/>

                <body name="katana/gripper" pos="0.0323 0 0">
                  <inertial pos="0.0144 0 0" mass="0.0552136"
                            fullinertia="1.147e-5 1.383e-5 1.129e-5 0 7e-9 0"/>
                  <geom class="visual" type="box" size="0.02425 0.025 0.025" pos="0.02425 0 0"/>
                  <geom class="collision" type="box" size="0.02425 0.025 0.025" pos="0.02425 0 0"/>
                  <!-- Eye-in-hand camera (assumed mount, reference section 7): a housing on the gripper's
                       +z side, the optical centre 0.046 m ahead of the gripper-link origin and 0.05 m off
                       the approach axis, looking along the approach axis (+x). Image up is gripper +z, so
                       the fingers, 0.037 m below the optical axis, stay out of the 45 deg vertical view. -->
                  <geom name="katana/camera_housing" class="visual" type="box" size="0.018 0.02 0.012"
                        pos="0.026 0 0.045" material="katana/dark"/>
                  <geom class="collision" type="box" size="0.018 0.02 0.012" pos="0.026 0 0.045"/>
                  <camera name="eye_in_hand" pos="0.046 0 0.05" xyaxes="0 -1 0 0 0 1" fovy="45"/>
                  <site name="eye_in_hand" pos="0.046 0 0.05" size="0.004" group="4"/>
                  <site name="katana/tcp" pos="0.1182 0 0" size="0.004" group="4"/>

                  <body name="katana/r_finger" pos="0.034 0 0">
                    <inertial pos="0.0322 0.0252 0.0016" mass="0.0251722"
                              fullinertia="5.99e-6 1.976e-5 2.359e-5 -8.473e-6 1.448e-6 9.96e-7"/>
                    <joint name="katana/r_finger" class="finger"/>
                    <geom class="visual" type="box" size="0.02 0.01 0.0125" pos="0.012 0.035 0" material="katana/dark"/>
                    <geom class="visual" type="box" size="0.03 0.007 0.0125" pos="0.055 0.022 0" euler="0 0 -0.3" material="katana/dark"/>
                    <geom class="collision" type="box" size="0.03 0.007 0.0125" pos="0.055 0.022 0" euler="0 0 -0.3"/>
                  </body>
                  <body name="katana/l_finger" pos="0.034 0 0">
                    <inertial pos="0.0322 -0.0252 -0.0016" mass="0.0251722"
                              fullinertia="5.99e-6 1.976e-5 2.359e-5 8.473e-6 -1.448e-6 9.96e-7"/>
                    <joint name="katana/l_finger" class="finger" axis="0 0 -1"/>
                    <geom class="visual" type="box" size="0.02 0.01 0.0125" pos="0.012 -0.035 0" material="katana/dark"/>
                    <geom class="visual" type="box" size="0.03 0.007 0.0125" pos="0.055 -0.022 0" euler="0 0 0.3" material="katana/dark"/>
                    <geom class="collision" type="box" size="0.03 0.007 0.0125" pos="0.055 -0.022 0" euler="0 0 0.3"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <!-- One gripper motor drives both fingers (dependent_joints.yaml: l = r). -->
    <joint joint1="katana/l_finger" joint2="katana/r_finger" polycoef="0 1 0 0 0"/>
  </equality>

  <actuator>
    <position name="katana/motor1_pan" class="pan" joint="katana/motor1_pan"/>
    <position name="katana/motor2_lift" class="shoulder" joint="katana/motor2_lift"/>
    <position name="katana/motor3_lift" class="elbow" joint="katana/motor3_lift"/>
    <position name="katana/motor4_lift" class="wrist_pitch" joint="katana/motor4_lift"/>
    <position name="katana/motor5_wrist_roll" class="wrist_roll" joint="katana/motor5_wrist_roll"/>
    <position name="katana/gripper" class="finger" joint="katana/r_finger"/>
    <velocity name="katana/motor1_pan_velocity" class="pan_velocity" joint="katana/motor1_pan"/>
    <velocity name="katana/motor2_lift_velocity" class="shoulder_velocity" joint="katana/motor2_lift"/>
    <velocity name="katana/motor3_lift_velocity" class="elbow_velocity" joint="katana/motor3_lift"/>
    <velocity name="katana/motor4_lift_velocity" class="wrist_pitch_velocity" joint="katana/motor4_lift"/>
    <velocity name="katana/motor5_wrist_roll_velocity" class="wrist_roll_velocity" joint="katana/motor5_wrist_roll"/>
  </actuator>

  <keyframe>
    <!-- ctrl: 6 position targets (5 arm joints, gripper), then 5 joint velocity targets.
         Candle pose: arm straight up (reference section 8). -->
    <key name="home" qpos="0 1.5707963 0 0 0 0 0" ctrl="0 1.5707963 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
