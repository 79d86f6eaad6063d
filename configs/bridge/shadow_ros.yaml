# The real Shadow Hand through `tac2motion ros-adapter` and Shadow's ROS 1
# driver (sr_robot, Noetic). Start the adapter and deploy with this file:
#   tac2motion ros-adapter --bridge configs/bridge/shadow_ros.yaml
#   tac2motion deploy --bridge configs/bridge/shadow_ros.yaml --policy P.pt
dds:
  domain_id: 42
  loopback_only: true   # adapter and deploy on the same machine
  shared_memory: false  # see hw/bridge_config.h: a killed peer stalls the writer
hand:
  kind: real            # deploy commands J0 = J1 + J2 of FF, MF, RF, LF
  rate: 60              # Hz, the adapter's loop: one trajectory per tick
  watchdog_timeout: 0.25
  max_step: 0.1         # rad per adapter tick
deploy:
  rate: 0               # Hz, the controller; 0 = the policy's own rate
  tactile: kinematic    # the real hand has no simulated taxels
ros:
  master_uri: ""        # "" = $ROS_MASTER_URI
  node_name: t2m_ros_adapter
  joint_states_topic: /joint_states
  controller: rh_trajectory_controller   # commands on /<controller>/command
  joint_prefix: rh_     # lh_ for a left hand
  time_from_start: 0.05 # s for the driver to reach each target
  state_timeout: 0.25   # s without /joint_states -> e-stop, hold
  # The fingertip PST sensors, for a policy trained with
  # tactile.observation: pressure (deploy --tactile hand); calibrate per hand:
  # pst_zero unloaded, pst_full_scale pressed with the policy's full scale.
  tactile_topic: ""     # Shadow's driver: /rh/tactile (sr_robot_msgs/ShadowPST)
  pst_zero: 0
  pst_full_scale: 1000
