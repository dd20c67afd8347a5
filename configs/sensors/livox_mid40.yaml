# Livox Mid-40: one beam steered by a pair of rotating prisms through a 38.4 degree circular field
# of view in a non-repetitive rosette.
source: "Livox Mid-40 specifications (Livox Mid Series User Manual v1.0, 2019, Specifications appendix)"
type: pattern_lidar
name: livox_mid40
pattern:
  kind: rosette
  # Datasheet: 38.4 deg circular field of view, 100,000 points/s.
  fov_deg: 38.4
  points_per_second: 100000.0
  # EXAMPLE VALUES, not published by Livox: counter-rotating prism rates chosen so that the petals
  # pass the centre about 300 times a second and the rates have no small common divisor (the
  # pattern repeats only after 10 s), which gives the growing-coverage rosette the Mid-40 shows.
  rotor_frequencies_hz: [170.2, -130.9]
  rotor_phases_deg: [0.0, 0.0]
# 0.1 s frames: the Livox ROS driver's default publish rate of 10 Hz (not a datasheet figure).
scan_duration_s: 0.1
# Datasheet detection range: 90 m at 10%, 130 m at 20%, 260 m at 80% reflectivity (100 klx).
# The minimum (1 m) is approximate: a near blind zone, not a datasheet table entry.
range_min_m: 1.0
range_max_m: 260.0
# The SDK reports coordinates in millimetres (approximate as a range step).
range_resolution_m: 0.001
# Datasheet range precision: 2 cm (1 sigma at 20 m).
range_noise_sigma_m: 0.02
# Beam footprint, echoes and detection (off: set physics.enabled to true to simulate them; ideal
# scans never do). Divergence 0.03 deg horizontal x 0.28 deg vertical (Livox Mid series manual,
# Table 1.2.1) = 0.524 x 4.887 mrad. Echo separation 0.6 m = c * 4 ns / 2 for the 4 ns pulse of
# HELIOS++'s Mid-40 definition (APPROXIMATE). The Mid-40 reports one return: no dual mode.
# Detection calibrated to the manual's 90 m at 10 % (100 klx) with its false-alarm ratio < 0.01 %
# (1e-4); detection probability 0.9 ASSUMED. The model then gives 127.3 m at 20 % (manual: 130 m)
# and 254.6 m at 80 % (manual: 260 m).
physics:
  enabled: false
  # the wavelength materials are read at: Livox Mid series manual (905 nm)
  wavelength_nm: 905.0
  divergence_mrad: {horizontal: 0.524, vertical: 4.887}
  subrays: 19
  echo_separation_m: 0.6
  return_mode: strongest
  detection: {range_m: 90.0, reflectivity: 0.1, probability: 0.9, false_alarm_rate: 1.0e-4}
