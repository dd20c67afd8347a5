# Ouster OS1-128 (first generation): 128 channels, +22.5 to -22.5 degrees.
source: "Ouster OS1 High Resolution Imaging Lidar datasheet (first generation OS1-16/64/128)"
type: spinning_lidar
name: ouster_os1_128
# Horizontal resolution 512, 1024 or 2048 columns at 10 or 20 Hz (configurable); 2048 x 10 Hz here,
# the mode behind the datasheet's 2,621,440 points/s for this model.
rotation_hz: 10.0
columns_per_rotation: 2048
spin_direction: clockwise
# Datasheet: 0.8-120 m on an 80% Lambertian target (0.8-40 m at 10%).
range_min_m: 0.8
range_max_m: 120.0
# Datasheet range resolution: 1.2 cm.
range_resolution_m: 0.012
# Datasheet repeatability (1 sigma): +/-1.5 cm at SNR > 250, +/-3 cm at SNR 100, +/-10 cm at SNR 12.
# The SNR 100 figure is used for every return: approximate, noise that grows as the return weakens
# is not modelled.
range_noise_sigma_m: 0.03
# Beam footprint, echoes and detection (off: set physics.enabled to true to simulate them; ideal
# scans never do). Divergence 0.18 deg FWHM (datasheet, 128 channels) = 3.14 mrad, x 1.6986 for
# the full 1/e^2 width: 5.34 mrad. Echo separation 0.9 m = c * 6 ns / 2 for the 6 ns pulse of
# Isaac Sim's OS1 REV7 profile (APPROXIMATE for the first generation). Dual mode: the two
# strongest (Ouster "Return Order" documentation, Rev 7 firmware; first-generation firmware has
# one return). Detection: 0.8-40 m at 10 % (datasheet), false-alarm rate 1e-4 ("false positive
# rate of 1/10,000", datasheet), detection probability 0.9 (Ouster's Rev 7 figure): SNR_ref 5.0006,
# and 80 % targets reach 113.1 m (datasheet: 120 m). Range sigma against SNR: the datasheet's
# repeatability table (SNR 12: 10 cm, 100: 3 cm, > 250: 1.5 cm), read on the detection's SNR.
physics:
  enabled: false
  # the wavelength materials are read at: OS1 datasheet (850 nm)
  wavelength_nm: 850.0
  divergence_mrad: 5.34
  subrays: 19
  echo_separation_m: 0.9
  return_mode: strongest
  dual: strongest_second
  detection: {range_m: 40.0, reflectivity: 0.1, probability: 0.9, false_alarm_rate: 1.0e-4}
  range_sigma_snr: [[12.0, 0.10], [100.0, 0.03], [250.0, 0.015]]
# APPROXIMATE beam table: evenly spaced between the datasheet's extreme angles, top beam first
# (Ouster numbers channel 0 at the top). Each unit reports its own beam_altitude_angles and
# beam_azimuth_angles (a stagger of a few degrees) from its intrinsic calibration; load those for
# faithful results. Azimuth offsets are zero here. All channels of a column fire together (one
# timestamp per measurement block), so no firing offsets.
channels:
  - {elevation_deg: 22.5000}
  - {elevation_deg: 22.1457}
  - {elevation_deg: 21.7913}
  - {elevation_deg: 21.4370}
  - {elevation_deg: 21.0827}
  - {elevation_deg: 20.7283}
  - {elevation_deg: 20.3740}
  - {elevation_deg: 20.0197}
  - {elevation_deg: 19.6654}
  - {elevation_deg: 19.3110}
  - {elevation_deg: 18.9567}
  - {elevation_deg: 18.6024}
  - {elevation_deg: 18.2480}
  - {elevation_deg: 17.8937}
  - {elevation_deg: 17.5394}
  - {elevation_deg: 17.1850}
  - {elevation_deg: 16.8307}
  - {elevation_deg: 16.4764}
  - {elevation_deg: 16.1220}
  - {elevation_deg: 15.7677}
  - {elevation_deg: 15.4134}
  - {elevation_deg: 15.0591}
  - {elevation_deg: 14.7047}
  - {elevation_deg: 14.3504}
  - {elevation_deg: 13.9961}
  - {elevation_deg: 13.6417}
  - {elevation_deg: 13.2874}
  - {elevation_deg: 12.9331}
  - {elevation_deg: 12.5787}
  - {elevation_deg: 12.2244}
  - {elevation_deg: 11.8701}
  - {elevation_deg: 11.5157}
  - {elevation_deg: 11.1614}
  - {elevation_deg: 10.8071}
  - {elevation_deg: 10.4528}
  - {elevation_deg: 10.0984}
  - {elevation_deg: 9.7441}
  - {elevation_deg: 9.3898}
  - {elevation_deg: 9.0354}
  - {elevation_deg: 8.6811}
  - {elevation_deg: 8.3268}
  - {elevation_deg: 7.9724}
  - {elevation_deg: 7.6181}
  - {elevation_deg: 7.2638}
  - {elevation_deg: 6.9094}
  - {elevation_deg: 6.5551}
  - {elevation_deg: 6.2008}
  - {elevation_deg: 5.8465}
  - {elevation_deg: 5.4921}
  - {elevation_deg: 5.1378}
  - {elevation_deg: 4.7835}
  - {elevation_deg: 4.4291}
  - {elevation_deg: 4.0748}
  - {elevation_deg: 3.7205}
  - {elevation_deg: 3.3661}
  - {elevation_deg: 3.0118}
  - {elevation_deg: 2.6575}
  - {elevation_deg: 2.3031}
  - {elevation_deg: 1.9488}
  - {elevation_deg: 1.5945}
  - {elevation_deg: 1.2402}
  - {elevation_deg: 0.8858}
  - {elevation_deg: 0.5315}
  - {elevation_deg: 0.1772}
  - {elevation_deg: -0.1772}
  - {elevation_deg: -0.5315}
  - {elevation_deg: -0.8858}
  - {elevation_deg: -1.2402}
  - {elevation_deg: -1.5945}
  - {elevation_deg: -1.9488}
  - {elevation_deg: -2.3031}
  - {elevation_deg: -2.6575}
  - {elevation_deg: -3.0118}
  - {elevation_deg: -3.3661}
  - {elevation_deg: -3.7205}
  - {elevation_deg: -4.0748}
  - {elevation_deg: -4.4291}
  - {elevation_deg: -4.7835}
  - {elevation_deg: -5.1378}
  - {elevation_deg: -5.4921}
  - {elevation_deg: -5.8465}
  - {elevation_deg: -6.2008}
  - {elevation_deg: -6.5551}
  - {elevation_deg: -6.9094}
  - {elevation_deg: -7.2638}
  - {elevation_deg: -7.6181}
  - {elevation_deg: -7.9724}
  - {elevation_deg: -8.3268}
  - {elevation_deg: -8.6811}
  - {elevation_deg: -9.0354}
  - {elevation_deg: -9.3898}
  - {elevation_deg: -9.7441}
  - {elevation_deg: -10.0984}
  - {elevation_deg: -10.4528}
  - {elevation_deg: -10.8071}
  - {elevation_deg: -11.1614}
  - {elevation_deg: -11.5157}
  - {elevation_deg: -11.8701}
  - {elevation_deg: -12.2244}
  - {elevation_deg: -12.5787}
  - {elevation_deg: -12.9331}
  - {elevation_deg: -13.2874}
  - {elevation_deg: -13.6417}
  - {elevation_deg: -13.9961}
  - {elevation_deg: -14.3504}
  - {elevation_deg: -14.7047}
  - {elevation_deg: -15.0591}
  - {elevation_deg: -15.4134}
  - {elevation_deg: -15.7677}
  - {elevation_deg: -16.1220}
  - {elevation_deg: -16.4764}
  - {elevation_deg: -16.8307}
  - {elevation_deg: -17.1850}
  - {elevation_deg: -17.5394}
  - {elevation_deg: -17.8937}
  - {elevation_deg: -18.2480}
  - {elevation_deg: -18.6024}
  - {elevation_deg: -18.9567}
  - {elevation_deg: -19.3110}
  - {elevation_deg: -19.6654}
  - {elevation_deg: -20.0197}
  - {elevation_deg: -20.3740}
  - {elevation_deg: -20.7283}
  - {elevation_deg: -21.0827}
  - {elevation_deg: -21.4370}
  - {elevation_deg: -21.7913}
  - {elevation_deg: -22.1457}
  - {elevation_deg: -22.5000}
