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
