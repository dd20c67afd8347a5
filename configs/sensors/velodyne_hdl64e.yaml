# Velodyne HDL-64E (S2): 64 channels in two blocks of 32, +2.0 to -24.8 degrees.
source: "Velodyne HDL-64E S2 datasheet and HDL-64E S2/S2.1 User's Manual and Programming Guide (63-HDL64E S2)"
# EXAMPLE CALIBRATION. Every HDL-64E ships with its own per-laser calibration (db.xml: vertical and
# rotational corrections, distance and offset corrections). The angles below are not any unit's:
# they are an even spacing within each block that keeps the datasheet's extremes (+2.0 and
# -24.8 deg) and the manual's nominal spacing (about 1/3 deg in the upper block, about 1/2 deg in
# the lower block; here 1/3 and 15.97/31 = 0.515 deg). Rotational corrections, which reach a few
# degrees on real units, are all zero here. Load a unit's own table for faithful results.
type: spinning_lidar
name: velodyne_hdl64e
# 5-15 Hz (S2), 10 Hz here. The S2 datasheet gives over 1.333 million points/s: at 10 Hz that is
# about 2083 firings per laser per turn (approximate; the real count follows the motor speed).
rotation_hz: 10.0
columns_per_rotation: 2083
spin_direction: clockwise
# Datasheet: 50 m on pavement (~10% reflectivity), 120 m on cars and foliage (~80%). The minimum is
# not a datasheet figure: 0.9 m is an approximate near cut-off.
range_min_m: 0.9
range_max_m: 120.0
# Distances are reported in 2 mm steps (user manual, data packet format).
range_resolution_m: 0.002
# Datasheet accuracy < 2 cm (1 sigma), used as the 1-sigma noise.
range_noise_sigma_m: 0.02
# Beam footprint, echoes and detection (off: set physics.enabled to true to simulate them; ideal
# scans never do). Divergence 2 mrad FWHM = 3.4 mrad full 1/e^2 (HELIOS++ scanner definition,
# citing "Static Calibration and Analysis of the Velodyne HDL-64E S2"). Echo separation 1 m: the
# VLS-128 manual's figure (section 6.2.3), APPROXIMATE here. Dual mode: Velodyne's strongest + last
# (VLP-16/VLP-32C manuals section 9; assumed for this head). Detection calibrated to the
# datasheet's 50 m at ~10 % (pavement); the detection probability 0.9 and false-alarm rate 1e-4
# at that point are ASSUMED (Ouster's figures; Velodyne publishes none). The model then gives
# 80 % targets 141 m, beyond the datasheet's 120 m on cars and foliage.
physics:
  enabled: false
  # the wavelength materials are read at: HDL-64E datasheet (905 nm)
  wavelength_nm: 905.0
  divergence_mrad: 3.4
  subrays: 19
  echo_separation_m: 1.0
  return_mode: strongest
  dual: strongest_last
  detection: {range_m: 50.0, reflectivity: 0.1, probability: 0.9, false_alarm_rate: 1.0e-4}
# Channels 0-31: upper block, top to bottom; 32-63: lower block, top to bottom. No firing offsets:
# the lasers of a column are taken to fire at its start (the real blocks fire in sequence).
channels:
  - {elevation_deg: 2.000}
  - {elevation_deg: 1.667}
  - {elevation_deg: 1.333}
  - {elevation_deg: 1.000}
  - {elevation_deg: 0.667}
  - {elevation_deg: 0.333}
  - {elevation_deg: 0.000}
  - {elevation_deg: -0.333}
  - {elevation_deg: -0.667}
  - {elevation_deg: -1.000}
  - {elevation_deg: -1.333}
  - {elevation_deg: -1.667}
  - {elevation_deg: -2.000}
  - {elevation_deg: -2.333}
  - {elevation_deg: -2.667}
  - {elevation_deg: -3.000}
  - {elevation_deg: -3.333}
  - {elevation_deg: -3.667}
  - {elevation_deg: -4.000}
  - {elevation_deg: -4.333}
  - {elevation_deg: -4.667}
  - {elevation_deg: -5.000}
  - {elevation_deg: -5.333}
  - {elevation_deg: -5.667}
  - {elevation_deg: -6.000}
  - {elevation_deg: -6.333}
  - {elevation_deg: -6.667}
  - {elevation_deg: -7.000}
  - {elevation_deg: -7.333}
  - {elevation_deg: -7.667}
  - {elevation_deg: -8.000}
  - {elevation_deg: -8.333}
  - {elevation_deg: -8.830}
  - {elevation_deg: -9.345}
  - {elevation_deg: -9.860}
  - {elevation_deg: -10.375}
  - {elevation_deg: -10.891}
  - {elevation_deg: -11.406}
  - {elevation_deg: -11.921}
  - {elevation_deg: -12.436}
  - {elevation_deg: -12.951}
  - {elevation_deg: -13.466}
  - {elevation_deg: -13.982}
  - {elevation_deg: -14.497}
  - {elevation_deg: -15.012}
  - {elevation_deg: -15.527}
  - {elevation_deg: -16.042}
  - {elevation_deg: -16.557}
  - {elevation_deg: -17.073}
  - {elevation_deg: -17.588}
  - {elevation_deg: -18.103}
  - {elevation_deg: -18.618}
  - {elevation_deg: -19.133}
  - {elevation_deg: -19.648}
  - {elevation_deg: -20.164}
  - {elevation_deg: -20.679}
  - {elevation_deg: -21.194}
  - {elevation_deg: -21.709}
  - {elevation_deg: -22.224}
  - {elevation_deg: -22.739}
  - {elevation_deg: -23.255}
  - {elevation_deg: -23.770}
  - {elevation_deg: -24.285}
  - {elevation_deg: -24.800}
