# Velodyne VLP-16 (Puck): 16 channels, 30 degree vertical field of view, 2 degrees apart.
source: "Velodyne LiDAR VLP-16 datasheet and VLP-16 User Manual (63-9243), laser timing and vertical angle tables"
type: spinning_lidar
name: velodyne_vlp16
# 5-20 Hz; 10 Hz is the factory default. At 10 Hz the datasheet's azimuth resolution is 0.2 deg:
# 1800 columns. (approximate: one firing cycle takes 55.296 us, so the true count is about 1808.4
# per turn; 1800 keeps whole columns at the nominal 0.2 deg.)
rotation_hz: 10.0
columns_per_rotation: 1800
spin_direction: clockwise
# Datasheet range "up to 100 m". The minimum is not a datasheet figure: 0.4 m is an approximate
# near cut-off of the kind the ROS velodyne_pointcloud driver applies by default.
range_min_m: 0.4
range_max_m: 100.0
# Distances are reported in 2 mm steps (user manual, data packet format).
range_resolution_m: 0.002
# Datasheet: range accuracy up to +/-3 cm (typical). Used as the 1-sigma noise: approximate, the
# datasheet states a typical bound, not a standard deviation.
range_noise_sigma_m: 0.03
# Beam footprint, echoes and detection (off: set physics.enabled to true to simulate them; ideal
# scans never do). Divergence 3.0 mrad horizontal x 1.5 mrad vertical (full 1/e^2): the VLP-16
# constants of RobotecGPULidar's multi-return test. Echo separation 1 m: the VLS-128 manual's
# figure (section 6.2.3), APPROXIMATE for the VLP-16, whose manual gives none. Dual mode:
# strongest + last, the second strongest when they coincide (VLP-16 user manual section 9). No
# detection model: the datasheet's "up to 100 m" names no reflectivity.
physics:
  enabled: false
  # the wavelength materials are read at: VLP-16 datasheet (Class 1 laser, 903 nm)
  wavelength_nm: 903.0
  divergence_mrad: {horizontal: 3.0, vertical: 1.5}
  subrays: 19
  echo_separation_m: 1.0
  return_mode: strongest
  dual: strongest_last
# Channels in laser id (firing) order. Each of the 16 lasers fires 2.304 us after the previous one
# within a firing sequence (user manual, laser timing). The user manual's vertical correction
# (a few mm of vertical offset per laser) is not modelled: every beam starts at the body origin.
channels:
  - {elevation_deg: -15.0, firing_offset_us: 0.0}
  - {elevation_deg: 1.0, firing_offset_us: 2.304}
  - {elevation_deg: -13.0, firing_offset_us: 4.608}
  - {elevation_deg: 3.0, firing_offset_us: 6.912}
  - {elevation_deg: -11.0, firing_offset_us: 9.216}
  - {elevation_deg: 5.0, firing_offset_us: 11.52}
  - {elevation_deg: -9.0, firing_offset_us: 13.824}
  - {elevation_deg: 7.0, firing_offset_us: 16.128}
  - {elevation_deg: -7.0, firing_offset_us: 18.432}
  - {elevation_deg: 9.0, firing_offset_us: 20.736}
  - {elevation_deg: -5.0, firing_offset_us: 23.04}
  - {elevation_deg: 11.0, firing_offset_us: 25.344}
  - {elevation_deg: -3.0, firing_offset_us: 27.648}
  - {elevation_deg: 13.0, firing_offset_us: 29.952}
  - {elevation_deg: -1.0, firing_offset_us: 32.256}
  - {elevation_deg: 15.0, firing_offset_us: 34.56}
