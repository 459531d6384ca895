<?xml version="1.0"?>
<!-- Written for ikplay's tests: a three-joint arm (revolute, continuous, revolute about a tilted axis) carrying a
     two-finger gripper whose right finger mirrors the left (mimic, multiplier -1) and whose left knuckle follows the
     left finger (mimic of a mimic: multiplier 10, offset 0.1, so 10 * (-1) * q: the chain composes). Fixed joints with
     non-zero rpy, a branch and an unlisted <transmission> element are there on purpose. -->
<robot name="gripper_arm">
  <link name="base"/>
  <link name="turret"/>
  <link name="upper"/>
  <link name="fore"/>
  <link name="palm"/>
  <link name="left_finger"/>
  <link name="right_finger"/>
  <link name="left_knuckle"/>
  <link name="camera"/>
  <joint name="turn" type="revolute">
    <parent link="base"/>
    <child link="turret"/>
    <origin xyz="0 0 0.2" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="shoulder" type="continuous">
    <parent link="turret"/>
    <child link="upper"/>
    <origin xyz="0.05 0 0.1" rpy="0.1 -0.2 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="wrist_mount" type="fixed">
    <parent link="fore"/>
    <child link="palm"/>
    <origin xyz="0.3 0 0" rpy="1.5707963267948966 0 0.25"/>
  </joint>
  <joint name="right_slide" type="prismatic">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0.08 -0.02 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.04" upper="0" effort="5" velocity="0.1"/>
    <mimic joint="left_slide" multiplier="-1" offset="0"/>
  </joint>
  <joint name="left_slide" type="prismatic">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0.08 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="5" velocity="0.1"/>
  </joint>
  <joint name="left_knuckle_joint" type="revolute">
    <parent link="left_finger"/>
    <child link="left_knuckle"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="right_slide" multiplier="10" offset="0.1"/>
  </joint>
  <joint name="camera_mount" type="fixed">
    <parent link="upper"/>
    <child link="camera"/>
    <origin xyz="0.2 0 0.05" rpy="0 0.5 0"/>
  </joint>
  <transmission name="left_slide_transmission"/>
</robot>
