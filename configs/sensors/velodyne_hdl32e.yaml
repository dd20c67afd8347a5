# Velodyne HDL-32E: 32 channels from -30.67 to +10.67 degrees, 4/3 degree apart.
source: "Velodyne LiDAR HDL-32E datasheet and HDL-32E User's Manual (63-9113), laser firing sequence and vertical angle table"
type: spinning_lidar
name: velodyne_hdl32e
# 5-20 Hz, 10 Hz default. A firing cycle is 46.08 us (40 slots of 1.152 us, 32 of them used), so
# one turn at 10 Hz holds 2170 cycles (about 0.166 deg apart; the datasheet gives 0.08-0.33 deg
# over 5-20 Hz). 2170 x 32 x 10 Hz = 694,400 points/s, the datasheet's "~700,000 points/s".
rotation_hz: 10.0
columns_per_rotation: 2170
spin_direction: clockwise
# Datasheet range 80-100 m; 100 m used. The minimum is not a datasheet figure: 0.4 m is an
# approximate near cut-off of the kind the ROS velodyne_pointcloud driver applies by default.
range_min_m: 0.4
range_max_m: 100.0
# Distances are reported in 2 mm steps (user manual, data packet format).
range_resolution_m: 0.002
# Datasheet accuracy < 2 cm (typical), used as the 1-sigma noise: approximate.
range_noise_sigma_m: 0.02
# Channels in laser id (firing) order, 1.152 us apart (user manual, firing sequence).
channels:
  - {elevation_deg: -30.67, firing_offset_us: 0.0}
  - {elevation_deg: -9.33, firing_offset_us: 1.152}
  - {elevation_deg: -29.33, firing_offset_us: 2.304}
  - {elevation_deg: -8.00, firing_offset_us: 3.456}
  - {elevation_deg: -28.00, firing_offset_us: 4.608}
  - {elevation_deg: -6.67, firing_offset_us: 5.76}
  - {elevation_deg: -26.67, firing_offset_us: 6.912}
  - {elevation_deg: -5.33, firing_offset_us: 8.064}
  - {elevation_deg: -25.33, firing_offset_us: 9.216}
  - {elevation_deg: -4.00, firing_offset_us: 10.368}
  - {elevation_deg: -24.00, firing_offset_us: 11.52}
  - {elevation_deg: -2.67, firing_offset_us: 12.672}
  - {elevation_deg: -22.67, firing_offset_us: 13.824}
  - {elevation_deg: -1.33, firing_offset_us: 14.976}
  - {elevation_deg: -21.33, firing_offset_us: 16.128}
  - {elevation_deg: 0.00, firing_offset_us: 17.28}
  - {elevation_deg: -20.00, firing_offset_us: 18.432}
  - {elevation_deg: 1.33, firing_offset_us: 19.584}
  - {elevation_deg: -18.67, firing_offset_us: 20.736}
  - {elevation_deg: 2.67, firing_offset_us: 21.888}
  - {elevation_deg: -17.33, firing_offset_us: 23.04}
  - {elevation_deg: 4.00, firing_offset_us: 24.192}
  - {elevation_deg: -16.00, firing_offset_us: 25.344}
  - {elevation_deg: 5.33, firing_offset_us: 26.496}
  - {elevation_deg: -14.67, firing_offset_us: 27.648}
  - {elevation_deg: 6.67, firing_offset_us: 28.8}
  - {elevation_deg: -13.33, firing_offset_us: 29.952}
  - {elevation_deg: 8.00, firing_offset_us: 31.104}
  - {elevation_deg: -12.00, firing_offset_us: 32.256}
  - {elevation_deg: 9.33, firing_offset_us: 33.408}
  - {elevation_deg: -10.67, firing_offset_us: 34.56}
  - {elevation_deg: 10.67, firing_offset_us: 35.712}
