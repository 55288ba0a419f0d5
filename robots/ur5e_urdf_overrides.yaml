# What robots/ur5e.urdf cannot say, for tauguard-gen --urdf-overrides.
#
# The chain: from base_link (REP-103 aligned, the frame the URDF's 'world' holds the robot
# by) to tool0 (the ROS-Industrial all-zeros tool frame). Leaving both out gives the same
# model (the root 'world', and the end of the only branch with moving joints, wrist_3_link,
# with flange, tool0 and ft_frame merged into it: they are massless frames); they are
# written so that the ends are stated, not inferred.
#
# Acceleration limits: Universal Robots does not publish them. 180 deg/s^2 for every joint
# is the value of UniversalRobots/Universal_Robots_ROS2_Description
# config/ur5e/joint_limits.yaml @1c32d8fb400b73213170000c48a84be4503b881a
# (max_acceleration: !degrees 180.0, "Acceleration limits are not publicly available, but
# needed for Time Optimal Trajectory Generation (TOTG) in MoveIt"). Like the LWR's 10 rad/s^2
# it bounds the fixed-point range analysis; it is not a claim about the robot.
#
# Friction and rotor inertia: none published (the URDF's <dynamics damping="0"
# friction="0"/> is ur_macro.xacro's placeholder), so none are given.
format: tauguard-urdf-overrides-1
base_link: base_link
tip_link: tool0
joints:
  - {name: shoulder_pan_joint, acceleration_deg_s2: 180}
  - {name: shoulder_lift_joint, acceleration_deg_s2: 180}
  - {name: elbow_joint, acceleration_deg_s2: 180}
  - {name: wrist_1_joint, acceleration_deg_s2: 180}
  - {name: wrist_2_joint, acceleration_deg_s2: 180}
  - {name: wrist_3_joint, acceleration_deg_s2: 180}
