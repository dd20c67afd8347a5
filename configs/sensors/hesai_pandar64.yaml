# Hesai Pandar64: 64 channels from +15 to -25 degrees, 0.167 degree apart between -6 and +2 degrees.
source: "Hesai Pandar64 64-Channel Mechanical LiDAR User Manual (specifications and Appendix I, channel distribution)"
type: spinning_lidar
name: hesai_pandar64
# 10 or 20 Hz; horizontal resolution 0.2 deg at 10 Hz: 1800 columns (1,152,000 points/s single return).
rotation_hz: 10.0
columns_per_rotation: 1800
spin_direction: clockwise
# Manual: measurement range 0.3-200 m (200 m at 10% reflectivity).
range_min_m: 0.3
range_max_m: 200.0
# Distances are reported in 4 mm units (point cloud data packet format).
range_resolution_m: 0.004
# Manual: range accuracy +/-2 cm (0.5-200 m), used as the 1-sigma noise: approximate.
range_noise_sigma_m: 0.02
# Echoes and detection (off: set physics.enabled to true to simulate them; ideal scans never do).
# No divergence: the manual read gives none, so one ray per beam (subrays 1). Dual mode: Hesai's
# last + strongest, the second strongest when they coincide (QT128C2X manual p. 34; assumed for the
# Pandar64). Detection calibrated to the manual's 200 m at 10 %; the detection probability 0.9 and
# false-alarm rate 1e-4 at that point are ASSUMED (Ouster's figures; the manual gives none).
physics:
  enabled: false
  # the wavelength materials are read at: Pandar64 manual (905 nm)
  wavelength_nm: 905.0
  subrays: 1
  return_mode: strongest
  dual: last_strongest
  detection: {range_m: 200.0, reflectivity: 0.1, probability: 0.9, false_alarm_rate: 1.0e-4}
# APPROXIMATE channel table, channel 1 (top) first: the manual's layout (five coarse channels at
# +15, +11, +8, +5, +3; a fine band from +2 to -6 in 1/6 deg steps; ten coarse channels below,
# down to -25) with rounded design values. The manual's design azimuth offsets (a few degrees per
# channel group) and per-channel firing times are left out (zero); each unit's calibration file
# holds its own angles.
channels:
  - {elevation_deg: 15.000}
  - {elevation_deg: 11.000}
  - {elevation_deg: 8.000}
  - {elevation_deg: 5.000}
  - {elevation_deg: 3.000}
  - {elevation_deg: 2.000}
  - {elevation_deg: 1.833}
  - {elevation_deg: 1.667}
  - {elevation_deg: 1.500}
  - {elevation_deg: 1.333}
  - {elevation_deg: 1.167}
  - {elevation_deg: 1.000}
  - {elevation_deg: 0.833}
  - {elevation_deg: 0.667}
  - {elevation_deg: 0.500}
  - {elevation_deg: 0.333}
  - {elevation_deg: 0.167}
  - {elevation_deg: 0.000}
  - {elevation_deg: -0.167}
  - {elevation_deg: -0.333}
  - {elevation_deg: -0.500}
  - {elevation_deg: -0.667}
  - {elevation_deg: -0.833}
  - {elevation_deg: -1.000}
  - {elevation_deg: -1.167}
  - {elevation_deg: -1.333}
  - {elevation_deg: -1.500}
  - {elevation_deg: -1.667}
  - {elevation_deg: -1.833}
  - {elevation_deg: -2.000}
  - {elevation_deg: -2.167}
  - {elevation_deg: -2.333}
  - {elevation_deg: -2.500}
  - {elevation_deg: -2.667}
  - {elevation_deg: -2.833}
  - {elevation_deg: -3.000}
  - {elevation_deg: -3.167}
  - {elevation_deg: -3.333}
  - {elevation_deg: -3.500}
  - {elevation_deg: -3.667}
  - {elevation_deg: -3.833}
  - {elevation_deg: -4.000}
  - {elevation_deg: -4.167}
  - {elevation_deg: -4.333}
  - {elevation_deg: -4.500}
  - {elevation_deg: -4.667}
  - {elevation_deg: -4.833}
  - {elevation_deg: -5.000}
  - {elevation_deg: -5.167}
  - {elevation_deg: -5.333}
  - {elevation_deg: -5.500}
  - {elevation_deg: -5.667}
  - {elevation_deg: -5.833}
  - {elevation_deg: -6.000}
  - {elevation_deg: -7.000}
  - {elevation_deg: -8.000}
  - {elevation_deg: -9.000}
  - {elevation_deg: -10.000}
  - {elevation_deg: -11.000}
  - {elevation_deg: -12.000}
  - {elevation_deg: -13.000}
  - {elevation_deg: -14.000}
  - {elevation_deg: -19.000}
  - {elevation_deg: -25.000}
