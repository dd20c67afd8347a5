# Intel RealSense D435 active stereo depth camera, depth stream at its full 1280 x 720 resolution.
source: "Intel RealSense D400 Series Product Family Datasheet (D415, D435), depth module specifications and depth RMS error"
type: depth_camera
name: realsense_d435
width_px: 1280
height_px: 720
# Datasheet depth field of view 87 x 58 deg (+/-3 deg). Square pixels from the horizontal figure
# give about 56 deg vertically, within that tolerance (fx = fy = 674.4 px); a unit's own calibrated
# intrinsics differ by a few percent.
hfov_deg: 87.0
# Datasheet minimum depth (Min-Z) at 1280 x 720: about 0.28 m. Maximum: about 10 m, varying with
# calibration, scene and lighting (approximate).
depth_min_m: 0.28
depth_max_m: 10.0
# Datasheet depth RMS error model: rms(z) = z^2 * subpixel / (focal length in px * baseline), with
# subpixel 0.08 (typical) and a 50 mm baseline: 0.08 / (674.4 px * 0.050 m) = 0.00237 per metre.
axial_noise_c2_per_m: 0.00237
