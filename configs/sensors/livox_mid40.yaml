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
