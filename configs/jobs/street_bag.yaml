# A Velodyne VLP-16 and a RealSense D435 depth camera on a car driving down the built-in street,
# recorded as one ROS 2 bag (rosbag2, MCAP storage):
#
#   sensorsim run configs/jobs/street_bag.yaml
#
# writes out/street_bag/street.mcap and its rosbag2 metadata.yaml. Topics:
#   /velodyne_vlp16/points                 sensor_msgs/msg/PointCloud2, Velodyne XYZIRT layout
#   /realsense_d435/depth/image            sensor_msgs/msg/Image (32FC1, metres)
#   /realsense_d435/depth/camera_info      sensor_msgs/msg/CameraInfo
#   /tf, /tf_static                        world -> each sensor at each frame; the camera's optical frame
# Open it in Foxglove (File > Open local file), or `ros2 bag play out/street_bag`.
scene: builtin:street
sensors:
  - velodyne_vlp16
  - realsense_d435
trajectory:
  # The street runs along x; the right-hand lane is y = -2.2, roof height 1.97 m: 10 m/s.
  poses:
    - {time_s: 0.0, position: [-2.5, -2.2, 1.97]}
    - {time_s: 0.5, position: [2.5, -2.2, 1.97]}
  # A VLP-16 rotation (10 Hz) and a camera frame every 0.1 s.
  frame_period_s: 0.1
  max_frames: 4
output: out/street_bag/street.mcap
seed: 0
layout: velodyne
depth_encoding: 32FC1
