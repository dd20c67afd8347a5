# Ouster OS1-64 (first generation): 64 channels, +16.6 to -16.6 degrees.
source: "Ouster OS1 High Resolution Imaging Lidar datasheet (first generation OS1-16/64/128)"
type: spinning_lidar
name: ouster_os1_64
# Horizontal resolution 512, 1024 or 2048 columns at 10 or 20 Hz (configurable); 2048 x 10 Hz here,
# the mode behind the datasheet's 1,310,720 points/s for this model.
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
# scans never do). Divergence 0.13 deg FWHM (datasheet, 16/64 channels) = 2.27 mrad, x 1.6986
# for the full 1/e^2 width: 3.86 mrad. Echo separation 0.9 m = c * 6 ns / 2 for the 6 ns pulse of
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
  divergence_mrad: 3.86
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
  - {elevation_deg: 16.6000}
  - {elevation_deg: 16.0730}
  - {elevation_deg: 15.5460}
  - {elevation_deg: 15.0190}
  - {elevation_deg: 14.4921}
  - {elevation_deg: 13.9651}
  - {elevation_deg: 13.4381}
  - {elevation_deg: 12.9111}
  - {elevation_deg: 12.3841}
  - {elevation_deg: 11.8571}
  - {elevation_deg: 11.3302}
  - {elevation_deg: 10.8032}
  - {elevation_deg: 10.2762}
  - {elevation_deg: 9.7492}
  - {elevation_deg: 9.2222}
  - {elevation_deg: 8.6952}
  - {elevation_deg: 8.1683}
  - {elevation_deg: 7.6413}
  - {elevation_deg: 7.1143}
  - {elevation_deg: 6.5873}
  - {elevation_deg: 6.0603}
  - {elevation_deg: 5.5333}
  - {elevation_deg: 5.0063}
  - {elevation_deg: 4.4794}
  - {elevation_deg: 3.9524}
  - {elevation_deg: 3.4254}
  - {elevation_deg: 2.8984}
  - {elevation_deg: 2.3714}
  - {elevation_deg: 1.8444}
  - {elevation_deg: 1.3175}
  - {elevation_deg: 0.7905}
  - {elevation_deg: 0.2635}
  - {elevation_deg: -0.2635}
  - {elevation_deg: -0.7905}
  - {elevation_deg: -1.3175}
  - {elevation_deg: -1.8444}
  - {elevation_deg: -2.3714}
  - {elevation_deg: -2.8984}
  - {elevation_deg: -3.4254}
  - {elevation_deg: -3.9524}
  - {elevation_deg: -4.4794}
  - {elevation_deg: -5.0063}
  - {elevation_deg: -5.5333}
  - {elevation_deg: -6.0603}
  - {elevation_deg: -6.5873}
  - {elevation_deg: -7.1143}
  - {elevation_deg: -7.6413}
  - {elevation_deg: -8.1683}
  - {elevation_deg: -8.6952}
  - {elevation_deg: -9.2222}
  - {elevation_deg: -9.7492}
  - {elevation_deg: -10.2762}
  - {elevation_deg: -10.8032}
  - {elevation_deg: -11.3302}
  - {elevation_deg: -11.8571}
  - {elevation_deg: -12.3841}
  - {elevation_deg: -12.9111}
  - {elevation_deg: -13.4381}
  - {elevation_deg: -13.9651}
  - {elevation_deg: -14.4921}
  - {elevation_deg: -15.0190}
  - {elevation_deg: -15.5460}
  - {elevation_deg: -16.0730}
  - {elevation_deg: -16.6000}
