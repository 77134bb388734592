<mujoco model="humanoid">
  <!-- The project's humanoid, about 1.72 m and 76.3 kg. Frames: x forward, y left, z up.
       Every body has an explicit inertial so MuJoCo and pinocchio see the same dynamics.
       Collision classes: robot geoms contype 2 / conaffinity 1 (no self-collision, they touch the
       world), world geoms contype 1 / conaffinity 3. Feet touch the ground only through four
       sole-corner spheres, the contact points of the whole-body controller. Head cameras: fovy 75
       deg, about 91 deg across at 4:3. Right gripper: the right jaw follows the driven left jaw
       through a joint equality, which pinocchio does not load (the jaws are independent there).
       Motor limits are repeated as joint actuatorfrcrange, where pinocchio reads effortLimit. -->
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>
  <default>
    <geom contype="2" conaffinity="1" friction="1.0 0.02 0.001" rgba="0.7 0.7 0.75 1"/>
    <joint limited="true" armature="0.01" damping="0.5"/>
    <site group="4" rgba="1 0.2 0.2 1"/>
    <motor ctrllimited="true" forcelimited="true"/>
    <default class="visual">
      <geom contype="0" conaffinity="0"/>
    </default>
    <default class="sole_contact">
      <geom type="sphere" size="0.01" rgba="0.2 0.2 0.2 1" condim="3" friction="1.0 0.02 0.001"/>
    </default>
    <default class="leg">
      <joint armature="0.1" damping="2.0"/>
    </default>
    <default class="spine">
      <joint armature="0.1" damping="2.0"/>
    </default>
    <default class="neck">
      <joint armature="0.01" damping="0.2"/>
    </default>
    <default class="arm">
      <joint armature="0.05" damping="1.0"/>
    </default>
    <default class="wrist">
      <joint armature="0.02" damping="0.3"/>
    </default>
    <default class="finger">
      <joint armature="0.001" damping="0.02"/>
    </default>
    <default class="gripper">
      <joint armature="0.01" damping="2.0"/>
    </default>
  </default>
  <worldbody>
    <body name="pelvis" pos="0 0 0.96">
      <freejoint name="floating_base"/>
      <inertial pos="0 0 0.02" mass="10" diaginertia="0.0963333 0.0483333 0.102"/>
      <geom name="pelvis_geom" type="box" size="0.09 0.14 0.07" pos="0 0 0.02"/>
      <site name="imu" pos="0 0 0.03" size="0.01"/>
      <body name="left_hip_yaw_link" pos="0 0.09 -0.06">
        <inertial pos="0 0 -0.02" mass="1" diaginertia="0.001 0.001 0.001"/>
        <joint name="left_hip_yaw" actuatorfrcrange="-150 150" class="leg" axis="0 0 1" range="-0.5 0.8"/>
        <geom name="left_hip_yaw_geom" type="sphere" size="0.045" pos="0 0 -0.02"/>
        <body name="left_hip_roll_link" pos="0 0 -0.02">
          <inertial pos="0 0 0" mass="1.2" diaginertia="0.0012 0.0012 0.0012"/>
          <joint name="left_hip_roll" actuatorfrcrange="-250 250" class="leg" axis="1 0 0" range="-0.4 0.8"/>
          <geom name="left_hip_roll_geom" type="cylinder" size="0.05 0.05" euler="0 1.5708 0"/>
          <body name="left_thigh" pos="0 0 0">
            <inertial pos="0 0 -0.17" mass="7" diaginertia="0.101908 0.101908 0.01715"/>
            <joint name="left_hip_pitch" actuatorfrcrange="-250 250" class="leg" axis="0 1 0" range="-2.2 0.6"/>
            <geom name="left_thigh_geom" type="capsule" fromto="0 0 0 0 0 -0.36" size="0.065"/>
            <body name="left_shank" pos="0 0 -0.40">
              <inertial pos="0 0 -0.16" mass="3.5" diaginertia="0.0488542 0.0488542 0.004375"/>
              <joint name="left_knee" actuatorfrcrange="-300 300" class="leg" axis="0 1 0" range="0 2.4"/>
              <geom name="left_shank_geom" type="capsule" fromto="0 0 0 0 0 -0.36" size="0.05"/>
              <body name="left_ankle_pitch_link" pos="0 0 -0.40">
                <inertial pos="0 0 0" mass="0.3" diaginertia="0.000108 0.000108 0.000108"/>
                <joint name="left_ankle_pitch" actuatorfrcrange="-200 200" class="leg" axis="0 1 0" range="-0.8 0.6"/>
                <geom name="left_ankle_geom" type="cylinder" size="0.03 0.035" euler="1.5708 0 0"/>
                <body name="left_foot" pos="0 0 0">
                  <inertial pos="0.03 0 -0.055" mass="1.2" diaginertia="0.00146 0.00601 0.00697"/>
                  <joint name="left_ankle_roll" actuatorfrcrange="-150 150" class="leg" axis="1 0 0" range="-0.4 0.4"/>
                  <geom name="left_foot_geom" class="visual" type="box" size="0.12 0.055 0.025" pos="0.03 0 -0.055"/>
                  <geom name="left_sole_front_left" class="sole_contact" pos="0.15 0.05 -0.07"/>
                  <geom name="left_sole_front_right" class="sole_contact" pos="0.15 -0.05 -0.07"/>
                  <geom name="left_sole_back_left" class="sole_contact" pos="-0.09 0.05 -0.07"/>
                  <geom name="left_sole_back_right" class="sole_contact" pos="-0.09 -0.05 -0.07"/>
                  <site name="left_sole_front_left_site" pos="0.15 0.05 -0.08" size="0.005"/>
                  <site name="left_sole_front_right_site" pos="0.15 -0.05 -0.08" size="0.005"/>
                  <site name="left_sole_back_left_site" pos="-0.09 0.05 -0.08" size="0.005"/>
                  <site name="left_sole_back_right_site" pos="-0.09 -0.05 -0.08" size="0.005"/>
                  <site name="left_sole" pos="0.03 0 -0.08" size="0.01"/>
                  <site name="left_ankle_ft" pos="0 0 0" size="0.01"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_yaw_link" pos="0 -0.09 -0.06">
        <inertial pos="0 0 -0.02" mass="1" diaginertia="0.001 0.001 0.001"/>
        <joint name="right_hip_yaw" actuatorfrcrange="-150 150" class="leg" axis="0 0 1" range="-0.8 0.5"/>
        <geom name="right_hip_yaw_geom" type="sphere" size="0.045" pos="0 0 -0.02"/>
        <body name="right_hip_roll_link" pos="0 0 -0.02">
          <inertial pos="0 0 0" mass="1.2" diaginertia="0.0012 0.0012 0.0012"/>
          <joint name="right_hip_roll" actuatorfrcrange="-250 250" class="leg" axis="1 0 0" range="-0.8 0.4"/>
          <geom name="right_hip_roll_geom" type="cylinder" size="0.05 0.05" euler="0 1.5708 0"/>
          <body name="right_thigh" pos="0 0 0">
            <inertial pos="0 0 -0.17" mass="7" diaginertia="0.101908 0.101908 0.01715"/>
            <joint name="right_hip_pitch" actuatorfrcrange="-250 250" class="leg" axis="0 1 0" range="-2.2 0.6"/>
            <geom name="right_thigh_geom" type="capsule" fromto="0 0 0 0 0 -0.36" size="0.065"/>
            <body name="right_shank" pos="0 0 -0.40">
              <inertial pos="0 0 -0.16" mass="3.5" diaginertia="0.0488542 0.0488542 0.004375"/>
              <joint name="right_knee" actuatorfrcrange="-300 300" class="leg" axis="0 1 0" range="0 2.4"/>
              <geom name="right_shank_geom" type="capsule" fromto="0 0 0 0 0 -0.36" size="0.05"/>
              <body name="right_ankle_pitch_link" pos="0 0 -0.40">
                <inertial pos="0 0 0" mass="0.3" diaginertia="0.000108 0.000108 0.000108"/>
                <joint name="right_ankle_pitch" actuatorfrcrange="-200 200" class="leg" axis="0 1 0" range="-0.8 0.6"/>
                <geom name="right_ankle_geom" type="cylinder" size="0.03 0.035" euler="1.5708 0 0"/>
                <body name="right_foot" pos="0 0 0">
                  <inertial pos="0.03 0 -0.055" mass="1.2" diaginertia="0.00146 0.00601 0.00697"/>
                  <joint name="right_ankle_roll" actuatorfrcrange="-150 150" class="leg" axis="1 0 0" range="-0.4 0.4"/>
                  <geom name="right_foot_geom" class="visual" type="box" size="0.12 0.055 0.025" pos="0.03 0 -0.055"/>
                  <geom name="right_sole_front_left" class="sole_contact" pos="0.15 0.05 -0.07"/>
                  <geom name="right_sole_front_right" class="sole_contact" pos="0.15 -0.05 -0.07"/>
                  <geom name="right_sole_back_left" class="sole_contact" pos="-0.09 0.05 -0.07"/>
                  <geom name="right_sole_back_right" class="sole_contact" pos="-0.09 -0.05 -0.07"/>
                  <site name="right_sole_front_left_site" pos="0.15 0.05 -0.08" size="0.005"/>
                  <site name="right_sole_front_right_site" pos="0.15 -0.05 -0.08" size="0.005"/>
                  <site name="right_sole_back_left_site" pos="-0.09 0.05 -0.08" size="0.005"/>
                  <site name="right_sole_back_right_site" pos="-0.09 -0.05 -0.08" size="0.005"/>
                  <site name="right_sole" pos="0.03 0 -0.08" size="0.01"/>
                  <site name="right_ankle_ft" pos="0 0 0" size="0.01"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="spine_yaw_link" pos="0 0 0.10">
        <inertial pos="0 0 0.02" mass="1.5" diaginertia="0.0018 0.0018 0.0027"/>
        <joint name="spine_yaw" actuatorfrcrange="-150 150" class="spine" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="spine_yaw_geom" type="cylinder" size="0.06 0.03" pos="0 0 0.02"/>
        <body name="spine_pitch_link" pos="0 0 0.05">
          <inertial pos="0 0 0" mass="1" diaginertia="0.00115833 0.00125 0.00115833"/>
          <joint name="spine_pitch" actuatorfrcrange="-200 200" class="spine" axis="0 1 0" range="-0.4 1.0"/>
          <body name="chest" pos="0 0 0">
            <inertial pos="0 0 0.15" mass="18" diaginertia="0.2886 0.2076 0.2262"/>
            <joint name="spine_roll" actuatorfrcrange="-200 200" class="spine" axis="1 0 0" range="-0.4 0.4"/>
            <geom name="chest_geom" type="box" size="0.11 0.16 0.15" pos="0 0 0.15"/>
            <body name="neck_yaw_link" pos="0 0 0.33">
              <inertial pos="0 0 0.03" mass="0.5" diaginertia="0.00035 0.00035 0.0004"/>
              <joint name="neck_yaw" actuatorfrcrange="-10 10" class="neck" axis="0 0 1" range="-1.4 1.4"/>
              <geom name="neck_geom" type="capsule" fromto="0 0 0 0 0 0.06" size="0.035"/>
              <body name="head" pos="0 0 0.07">
                <inertial pos="0.01 0 0.1" mass="4" diaginertia="0.01936 0.01936 0.01936"/>
                <joint name="neck_pitch" actuatorfrcrange="-10 10" class="neck" axis="0 1 0" range="-0.6 1.0"/>
                <geom name="head_geom" type="sphere" size="0.11" pos="0.01 0 0.10"/>
                <site name="head_camera" pos="0.11 0 0.10" size="0.01"/>
                <camera name="head_left_color" pos="0.11 0.025 0.10" xyaxes="0 -1 0 0 0 1" fovy="75"/>
                <camera name="head_right_color" pos="0.11 -0.025 0.10" xyaxes="0 -1 0 0 0 1" fovy="75"/>
                <camera name="head_depth" pos="0.11 0 0.10" xyaxes="0 -1 0 0 0 1" fovy="75"/>
              </body>
            </body>
            <body name="left_shoulder_pitch_link" pos="0 0.2 0.20">
              <inertial pos="0 0 0" mass="1" diaginertia="0.001 0.001 0.001"/>
              <joint name="left_shoulder_pitch" actuatorfrcrange="-80 80" class="arm" axis="0 1 0" range="-3.1 1.2"/>
              <geom name="left_shoulder_geom" type="sphere" size="0.05"/>
              <body name="left_shoulder_roll_link" pos="0 0 0">
                <inertial pos="0 0.01 0" mass="0.8" diaginertia="0.000648 0.000648 0.000648"/>
                <joint name="left_shoulder_roll" actuatorfrcrange="-80 80" class="arm" axis="1 0 0" range="-0.3 3"/>
                <body name="left_upper_arm" pos="0 0 0">
                  <inertial pos="0 0 -0.13" mass="2.2" diaginertia="0.0154871 0.0154871 0.0022275"/>
                  <joint name="left_shoulder_yaw" actuatorfrcrange="-60 60" class="arm" axis="0 0 1" range="-1.6 1.6"/>
                  <geom name="left_upper_arm_geom" type="capsule" fromto="0 0 0 0 0 -0.26" size="0.045"/>
                  <body name="left_forearm" pos="0 0 -0.28">
                    <inertial pos="0 0 -0.1" mass="1.3" diaginertia="0.00571263 0.00571263 0.0009386"/>
                    <joint name="left_elbow" actuatorfrcrange="-60 60" class="arm" axis="0 -1 0" range="0 2.5"/>
                    <geom name="left_forearm_geom" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.038"/>
                    <body name="left_wrist_yaw_link" pos="0 0 -0.22">
                      <inertial pos="0 0 0" mass="0.3" diaginertia="0.000108 0.000108 0.000108"/>
                      <joint name="left_wrist_yaw" actuatorfrcrange="-40 40" class="wrist" axis="0 0 1" range="-1.6 1.6"/>
                      <body name="left_wrist_pitch_link" pos="0 0 -0.03">
                        <inertial pos="0 0 0" mass="0.2" diaginertia="7.2e-05 7.2e-05 7.2e-05"/>
                        <joint name="left_wrist_pitch" actuatorfrcrange="-40 40" class="wrist" axis="0 1 0" range="-1.0 1.0"/>
                        <geom name="left_wrist_geom" type="sphere" size="0.03"/>
                        <body name="left_palm" pos="0 0 -0.02">
                          <inertial pos="0 0 -0.05" mass="0.45" diaginertia="0.00040875 0.000615 0.00027375"/>
                          <joint name="left_wrist_roll" actuatorfrcrange="-40 40" class="wrist" axis="1 0 0" range="-1 1"/>
                          <geom name="left_palm_geom" type="box" size="0.04 0.015 0.05" pos="0 0 -0.05"/>
                          <site name="left_wrist_ft" pos="0 0 0" size="0.01"/>
                          <site name="left_palm_center" pos="0 -0.015 -0.06" size="0.01"/>
                          <body name="left_index_link" pos="0.03 0 -0.1">
                            <inertial pos="0 0 -0.04" mass="0.04" diaginertia="2.21433e-05 2.21433e-05 1.62e-06"/>
                            <joint name="left_index" actuatorfrcrange="-2 2" class="finger" axis="-1 0 0" range="0 1.6"/>
                            <geom name="left_index_geom" type="capsule" fromto="0 0 0 0 0 -0.08" size="0.009"/>
                          </body>
                          <body name="left_middle_link" pos="0.01 0 -0.1">
                            <inertial pos="0 0 -0.0425" mass="0.04" diaginertia="2.48933e-05 2.48933e-05 1.62e-06"/>
                            <joint name="left_middle" actuatorfrcrange="-2 2" class="finger" axis="-1 0 0" range="0 1.6"/>
                            <geom name="left_middle_geom" type="capsule" fromto="0 0 0 0 0 -0.085" size="0.009"/>
                          </body>
                          <body name="left_ring_link" pos="-0.01 0 -0.1">
                            <inertial pos="0 0 -0.04" mass="0.04" diaginertia="2.21433e-05 2.21433e-05 1.62e-06"/>
                            <joint name="left_ring" actuatorfrcrange="-2 2" class="finger" axis="-1 0 0" range="0 1.6"/>
                            <geom name="left_ring_geom" type="capsule" fromto="0 0 0 0 0 -0.08" size="0.009"/>
                          </body>
                          <body name="left_pinky_link" pos="-0.03 0 -0.1">
                            <inertial pos="0 0 -0.0325" mass="0.04" diaginertia="1.48933e-05 1.48933e-05 1.62e-06"/>
                            <joint name="left_pinky" actuatorfrcrange="-2 2" class="finger" axis="-1 0 0" range="0 1.6"/>
                            <geom name="left_pinky_geom" type="capsule" fromto="0 0 0 0 0 -0.065" size="0.009"/>
                          </body>
                          <body name="left_thumb_rotator_link" pos="0.04 -0.01 -0.03">
                            <inertial pos="0.01 0 0" mass="0.03" diaginertia="1.728e-06 1.728e-06 1.728e-06"/>
                            <joint name="left_thumb_rotator" actuatorfrcrange="-2 2" class="finger" axis="0 0 1" range="-1.6 0"/>
                            <body name="left_thumb_link" pos="0.015 0 0">
                              <inertial pos="0 0 -0.03" mass="0.04" diaginertia="1.3e-05 1.3e-05 2e-06"/>
                              <joint name="left_thumb_flexor" actuatorfrcrange="-2 2" class="finger" axis="-1 0 0" range="0 1.3"/>
                              <geom name="left_thumb_geom" type="capsule" fromto="0 0 0 0.02 0 -0.06" size="0.01"/>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="right_shoulder_pitch_link" pos="0 -0.2 0.20">
              <inertial pos="0 0 0" mass="1" diaginertia="0.001 0.001 0.001"/>
              <joint name="right_shoulder_pitch" actuatorfrcrange="-80 80" class="arm" axis="0 1 0" range="-3.1 1.2"/>
              <geom name="right_shoulder_geom" type="sphere" size="0.05"/>
              <body name="right_shoulder_roll_link" pos="0 0 0">
                <inertial pos="0 -0.01 0" mass="0.8" diaginertia="0.000648 0.000648 0.000648"/>
                <joint name="right_shoulder_roll" actuatorfrcrange="-80 80" class="arm" axis="1 0 0" range="-3 0.3"/>
                <body name="right_upper_arm" pos="0 0 0">
                  <inertial pos="0 0 -0.13" mass="2.2" diaginertia="0.0154871 0.0154871 0.0022275"/>
                  <joint name="right_shoulder_yaw" actuatorfrcrange="-60 60" class="arm" axis="0 0 1" range="-1.6 1.6"/>
                  <geom name="right_upper_arm_geom" type="capsule" fromto="0 0 0 0 0 -0.26" size="0.045"/>
                  <body name="right_forearm" pos="0 0 -0.28">
                    <inertial pos="0 0 -0.1" mass="1.3" diaginertia="0.00571263 0.00571263 0.0009386"/>
                    <joint name="right_elbow" actuatorfrcrange="-60 60" class="arm" axis="0 -1 0" range="0 2.5"/>
                    <geom name="right_forearm_geom" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.038"/>
                    <body name="right_wrist_yaw_link" pos="0 0 -0.22">
                      <inertial pos="0 0 0" mass="0.3" diaginertia="0.000108 0.000108 0.000108"/>
                      <joint name="right_wrist_yaw" actuatorfrcrange="-40 40" class="wrist" axis="0 0 1" range="-1.6 1.6"/>
                      <body name="right_wrist_pitch_link" pos="0 0 -0.03">
                        <inertial pos="0 0 0" mass="0.2" diaginertia="7.2e-05 7.2e-05 7.2e-05"/>
                        <joint name="right_wrist_pitch" actuatorfrcrange="-40 40" class="wrist" axis="0 1 0" range="-1.0 1.0"/>
                        <geom name="right_wrist_geom" type="sphere" size="0.03"/>
                        <body name="right_palm" pos="0 0 -0.02">
                          <inertial pos="0 0 -0.05" mass="0.45" diaginertia="0.00040875 0.000615 0.00027375"/>
                          <joint name="right_wrist_roll" actuatorfrcrange="-40 40" class="wrist" axis="1 0 0" range="-1 1"/>
                          <geom name="right_palm_geom" type="box" size="0.04 0.015 0.05" pos="0 0 -0.05"/>
                          <site name="right_wrist_ft" pos="0 0 0" size="0.01"/>
                          <site name="right_palm_center" pos="0 0.015 -0.06" size="0.01"/>
                          <body name="right_gripper_left_finger" pos="0 0.01 -0.1">
                            <inertial pos="0 0.005 -0.035" mass="0.08" diaginertia="3.33333e-05 3.86667e-05 6.66667e-06"/>
                            <joint name="right_gripper_left_finger" actuatorfrcrange="-100 100" class="gripper" type="slide" axis="0 1 0" range="0 0.045"/>
                            <geom name="right_gripper_left_finger_geom" type="box" size="0.015 0.005 0.035" pos="0 0.005 -0.035"/>
                          </body>
                          <body name="right_gripper_right_finger" pos="0 -0.01 -0.1">
                            <inertial pos="0 -0.005 -0.035" mass="0.08" diaginertia="3.33333e-05 3.86667e-05 6.66667e-06"/>
                            <joint name="right_gripper_right_finger" actuatorfrcrange="-100 100" class="gripper" type="slide" axis="0 -1 0" range="0 0.045"/>
                            <geom name="right_gripper_right_finger_geom" type="box" size="0.015 0.005 0.035" pos="0 -0.005 -0.035"/>
                          </body>
                        </body>
                      </body>
                    </body>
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
    <joint name="right_gripper_coupling" joint1="right_gripper_right_finger" joint2="right_gripper_left_finger" polycoef="0 1 0 0 0"/>
  </equality>
  <actuator>
    <motor name="left_hip_yaw_motor" joint="left_hip_yaw" ctrlrange="-150 150" forcerange="-150 150"/>
    <motor name="left_hip_roll_motor" joint="left_hip_roll" ctrlrange="-250 250" forcerange="-250 250"/>
    <motor name="left_hip_pitch_motor" joint="left_hip_pitch" ctrlrange="-250 250" forcerange="-250 250"/>
    <motor name="left_knee_motor" joint="left_knee" ctrlrange="-300 300" forcerange="-300 300"/>
    <motor name="left_ankle_pitch_motor" joint="left_ankle_pitch" ctrlrange="-200 200" forcerange="-200 200"/>
    <motor name="left_ankle_roll_motor" joint="left_ankle_roll" ctrlrange="-150 150" forcerange="-150 150"/>
    <motor name="right_hip_yaw_motor" joint="right_hip_yaw" ctrlrange="-150 150" forcerange="-150 150"/>
    <motor name="right_hip_roll_motor" joint="right_hip_roll" ctrlrange="-250 250" forcerange="-250 250"/>
    <motor name="right_hip_pitch_motor" joint="right_hip_pitch" ctrlrange="-250 250" forcerange="-250 250"/>
    <motor name="right_knee_motor" joint="right_knee" ctrlrange="-300 300" forcerange="-300 300"/>
    <motor name="right_ankle_pitch_motor" joint="right_ankle_pitch" ctrlrange="-200 200" forcerange="-200 200"/>
    <motor name="right_ankle_roll_motor" joint="right_ankle_roll" ctrlrange="-150 150" forcerange="-150 150"/>
    <motor name="spine_yaw_motor" joint="spine_yaw" ctrlrange="-150 150" forcerange="-150 150"/>
    <motor name="spine_pitch_motor" joint="spine_pitch" ctrlrange="-200 200" forcerange="-200 200"/>
    <motor name="spine_roll_motor" joint="spine_roll" ctrlrange="-200 200" forcerange="-200 200"/>
    <motor name="neck_yaw_motor" joint="neck_yaw" ctrlrange="-10 10" forcerange="-10 10"/>
    <motor name="neck_pitch_motor" joint="neck_pitch" ctrlrange="-10 10" forcerange="-10 10"/>
    <motor name="left_shoulder_pitch_motor" joint="left_shoulder_pitch" ctrlrange="-80 80" forcerange="-80 80"/>
    <motor name="left_shoulder_roll_motor" joint="left_shoulder_roll" ctrlrange="-80 80" forcerange="-80 80"/>
    <motor name="left_shoulder_yaw_motor" joint="left_shoulder_yaw" ctrlrange="-60 60" forcerange="-60 60"/>
    <motor name="left_elbow_motor" joint="left_elbow" ctrlrange="-60 60" forcerange="-60 60"/>
    <motor name="left_wrist_yaw_motor" joint="left_wrist_yaw" ctrlrange="-40 40" forcerange="-40 40"/>
    <motor name="left_wrist_pitch_motor" joint="left_wrist_pitch" ctrlrange="-40 40" forcerange="-40 40"/>
    <motor name="left_wrist_roll_motor" joint="left_wrist_roll" ctrlrange="-40 40" forcerange="-40 40"/>
    <motor name="right_shoulder_pitch_motor" joint="right_shoulder_pitch" ctrlrange="-80 80" forcerange="-80 80"/>
    <motor name="right_shoulder_roll_motor" joint="right_shoulder_roll" ctrlrange="-80 80" forcerange="-80 80"/>
    <motor name="right_shoulder_yaw_motor" joint="right_shoulder_yaw" ctrlrange="-60 60" forcerange="-60 60"/>
    <motor name="right_elbow_motor" joint="right_elbow" ctrlrange="-60 60" forcerange="-60 60"/>
    <motor name="right_wrist_yaw_motor" joint="right_wrist_yaw" ctrlrange="-40 40" forcerange="-40 40"/>
    <motor name="right_wrist_pitch_motor" joint="right_wrist_pitch" ctrlrange="-40 40" forcerange="-40 40"/>
    <motor name="right_wrist_roll_motor" joint="right_wrist_roll" ctrlrange="-40 40" forcerange="-40 40"/>
    <motor name="left_index_motor" joint="left_index" ctrlrange="-2 2" forcerange="-2 2"/>
    <motor name="left_middle_motor" joint="left_middle" ctrlrange="-2 2" forcerange="-2 2"/>
    <motor name="left_ring_motor" joint="left_ring" ctrlrange="-2 2" forcerange="-2 2"/>
    <motor name="left_pinky_motor" joint="left_pinky" ctrlrange="-2 2" forcerange="-2 2"/>
    <motor name="left_thumb_flexor_motor" joint="left_thumb_flexor" ctrlrange="-2 2" forcerange="-2 2"/>
    <motor name="left_thumb_rotator_motor" joint="left_thumb_rotator" ctrlrange="-2 2" forcerange="-2 2"/>
    <motor name="right_gripper_left_finger_motor" joint="right_gripper_left_finger" ctrlrange="-100 100" forcerange="-100 100"/>
  </actuator>
  <sensor>
    <framequat name="imu_orientation" objtype="site" objname="imu"/>
    <gyro name="imu_angular_velocity" site="imu"/>
    <accelerometer name="imu_linear_acceleration" site="imu"/>
    <force name="left_ankle_force" site="left_ankle_ft"/>
    <torque name="left_ankle_torque" site="left_ankle_ft"/>
    <force name="right_ankle_force" site="right_ankle_ft"/>
    <torque name="right_ankle_torque" site="right_ankle_ft"/>
    <force name="left_wrist_force" site="left_wrist_ft"/>
    <torque name="left_wrist_torque" site="left_wrist_ft"/>
    <force name="right_wrist_force" site="right_wrist_ft"/>
    <torque name="right_wrist_torque" site="right_wrist_ft"/>
  </sensor>
</mujoco>
