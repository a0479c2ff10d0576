<!-- Barrett BH8-282 three-finger hand, palm up (z up), palm base at the origin.
     Kinematics and dimensions: see models/README.md. Joint coupling (one motor per finger driving the
     proximal link and, through the gears, the distal link) and the TorqueSwitch breakaway are done by
     softbench::sim::BarrettHand, which sets the position targets of the actuators below each step. -->
<mujoco model="barrett_bh8">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="bh8">
      <joint damping="0.05" armature="0.002"/>
      <geom group="1" rgba="0.25 0.25 0.27 1" friction="0.8 0.005 0.0001" condim="3" contype="1"
            conaffinity="1" solref="0.004 1" solimp="0.95 0.99 0.001"/>
      <default class="bh8_link">
        <geom type="capsule" size="0.0095" mass="0.06"/>
      </default>
      <default class="bh8_spread">
        <joint range="0 3.1416" damping="0.5"/>
      </default>
      <default class="bh8_proximal">
        <joint range="0 2.44"/>
      </default>
      <default class="bh8_distal">
        <joint range="0 0.84"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="bh_palm" childclass="bh8">
      <!-- Palm: a disc whose top face sits just under the proximal joint axes (z = 0.0591). -->
      <geom name="palm" type="cylinder" size="0.062 0.0245" pos="0 0 0.0245" rgba="0.12 0.12 0.13 1"
            mass="0.8"/>
      <!-- F3: fixed knuckle, opposite F1 and F2. Knuckle frame x points to the palm centre. -->
      <body name="f3_knuckle" pos="0 0 0.0252" xyaxes="0 -1 0 1 0 0">
        <geom type="box" size="0.012 0.012 0.008" pos="-0.04 0 0.026" mass="0.05"/>
        <body name="f3_proximal" pos="-0.05 0 0.0339">
          <joint name="f3_proximal" class="bh8_proximal" axis="0 1 0"/>
          <geom name="f3_proximal" class="bh8_link" fromto="0 0 0 0 0 0.0699"/>
          <body name="f3_distal" pos="0 0 0.0699">
            <joint name="f3_distal" class="bh8_distal" axis="0 1 0"/>
            <geom name="f3_distal" class="bh8_link" fromto="0 0 0 0.0335 0 0.0372" size="0.0075" mass="0.04"/>
            <site name="f3_tip" pos="0.0335 0 0.0372" size="0.003"/>
          </body>
        </body>
      </body>
      <!-- F1 and F2: spread about vertical axes 0.025 m either side of the palm centre, mirrored. -->
      <body name="f1_knuckle" pos="-0.025 0 0.0252" xyaxes="0 1 0 -1 0 0">
        <joint name="f1_spread" class="bh8_spread" axis="0 0 -1"/>
        <geom type="box" size="0.012 0.012 0.008" pos="-0.04 0 0.026" mass="0.05"/>
        <body name="f1_proximal" pos="-0.05 0 0.0339">
          <joint name="f1_proximal" class="bh8_proximal" axis="0 1 0"/>
          <geom name="f1_proximal" class="bh8_link" fromto="0 0 0 0 0 0.0699"/>
          <body name="f1_distal" pos="0 0 0.0699">
            <joint name="f1_distal" class="bh8_distal" axis="0 1 0"/>
            <geom name="f1_distal" class="bh8_link" fromto="0 0 0 0.0335 0 0.0372" size="0.0075" mass="0.04"/>
            <site name="f1_tip" pos="0.0335 0 0.0372" size="0.003"/>
          </body>
        </body>
      </body>
      <body name="f2_knuckle" pos="0.025 0 0.0252" xyaxes="0 1 0 -1 0 0">
        <joint name="f2_spread" class="bh8_spread" axis="0 0 1"/>
        <geom type="box" size="0.012 0.012 0.008" pos="-0.04 0 0.026" mass="0.05"/>
        <body name="f2_proximal" pos="-0.05 0 0.0339">
          <joint name="f2_proximal" class="bh8_proximal" axis="0 1 0"/>
          <geom name="f2_proximal" class="bh8_link" fromto="0 0 0 0 0 0.0699"/>
          <body name="f2_distal" pos="0 0 0.0699">
            <joint name="f2_distal" class="bh8_distal" axis="0 1 0"/>
            <geom name="f2_distal" class="bh8_link" fromto="0 0 0 0.0335 0 0.0372" size="0.0075" mass="0.04"/>
            <site name="f2_tip" pos="0.0335 0 0.0372" size="0.003"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="bh_palm" body2="f1_knuckle"/>
    <exclude body1="bh_palm" body2="f2_knuckle"/>
    <exclude body1="bh_palm" body2="f3_knuckle"/>
    <exclude body1="f1_knuckle" body2="f1_proximal"/>
    <exclude body1="f2_knuckle" body2="f2_proximal"/>
    <exclude body1="f3_knuckle" body2="f3_proximal"/>
    <!-- The three fingertips can meet above a small object; the scripts never squeeze that far on
         purpose, and a fingertip-on-fingertip push would read as object force on the strain gauges. -->
    <exclude body1="f1_distal" body2="f2_distal"/>
    <exclude body1="f1_distal" body2="f3_distal"/>
    <exclude body1="f2_distal" body2="f3_distal"/>
  </contact>

  <!-- One spread motor turns F1 and F2 symmetrically. -->
  <equality>
    <joint name="spread_coupling" joint1="f2_spread" joint2="f1_spread" polycoef="0 1 0 0 0"/>
    <!-- The proximal worm gears: not back-drivable, so a proximal link that broke away stays where it
         stopped while its distal link closes. BarrettHand switches each on at breakaway (at the
         link's angle) and off when the clutch re-engages. -->
    <joint name="f1_worm_gear" joint1="f1_proximal" polycoef="0 0 0 0 0" active="false"/>
    <joint name="f2_worm_gear" joint1="f2_proximal" polycoef="0 0 0 0 0" active="false"/>
    <joint name="f3_worm_gear" joint1="f3_proximal" polycoef="0 0 0 0 0" active="false"/>
  </equality>

  <!-- Position servos on the joints; BarrettHand maps motor angles to their targets. The force
       ranges bound the grip so fingers never push between the object's element geoms. -->
  <actuator>
    <position name="spread" joint="f1_spread" kp="20" ctrlrange="0 3.1416" forcerange="-2 2"/>
    <position name="f1_proximal" joint="f1_proximal" kp="20" ctrlrange="0 2.44" forcerange="-1.2 1.2"/>
    <position name="f1_distal" joint="f1_distal" kp="4" ctrlrange="0 0.84" forcerange="-0.4 0.4"/>
    <position name="f2_proximal" joint="f2_proximal" kp="20" ctrlrange="0 2.44" forcerange="-1.2 1.2"/>
    <position name="f2_distal" joint="f2_distal" kp="4" ctrlrange="0 0.84" forcerange="-0.4 0.4"/>
    <position name="f3_proximal" joint="f3_proximal" kp="20" ctrlrange="0 2.44" forcerange="-1.2 1.2"/>
    <position name="f3_distal" joint="f3_distal" kp="4" ctrlrange="0 0.84" forcerange="-0.4 0.4"/>
  </actuator>
</mujoco>
