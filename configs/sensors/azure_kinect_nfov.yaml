# Microsoft Azure Kinect DK time-of-flight depth camera, narrow field of view, unbinned mode.
source: "Azure Kinect DK hardware specifications and Azure Kinect DK depth camera pages (Microsoft documentation): depth modes, operating ranges, systematic and random error"
type: depth_camera
name: azure_kinect_nfov
# NFOV unbinned: 640 x 576 pixels, 75 x 65 deg field of view, operating range 0.5-3.86 m.
width_px: 640
height_px: 576
# APPROXIMATE intrinsics: a pinhole with the specified fields of view (fx = 417 px, fy = 452 px).
# The real camera has a strongly distorted lens and an octagonal valid region; a unit's factory
# calibration (with its distortion model) differs, especially toward the corners.
hfov_deg: 75.0
vfov_deg: 65.0
depth_min_m: 0.5
depth_max_m: 3.86
# Specification: random error standard deviation <= 17 mm (systematic error < 11 mm + 0.1% of
# distance, not modelled). The bound is used as a constant sigma: approximate.
axial_noise_c0_m: 0.017
# Time of flight by principle (off: set principle.enabled to true and remove axial_noise_c0_m to
# simulate it; ideal scans never do; it makes the image, not a cloud). The spec's corner: 17 mm
# (1 sigma) at 3.86 m for 15 % reflectivity, the noise growing as 1 / sqrt(signal) (this
# project's reading of the spec, not a published curve). Low-signal pixels (below a quarter of
# the corner's signal: ASSUMED) and depth edges give 0, as the SDK's depth does (multipath and
# mixed pixels at object edges are invalidated); edge_mode mix makes flying pixels instead.
principle:
  kind: time_of_flight
  enabled: false
  sigma_ref_m: 0.017
  range_ref_m: 3.86
  reflectivity_ref: 0.15
  low_signal_ratio: 0.25
  edge_mode: invalidate
  edge_threshold_m: 0.05
  edge_samples: 3
