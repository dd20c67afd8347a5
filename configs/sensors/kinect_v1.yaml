# Microsoft Kinect for Xbox 360 (Kinect v1): structured light (PrimeSense), depth at 640 x 480.
source: "Nguyen, Izadi & Lovell, Modeling Kinect Sensor Noise for Improved 3D Reconstruction and Tracking (3DIMPVT 2012); Khoshelham & Elberink, Sensors 12(2), 2012"
type: depth_camera
name: kinect_v1
width_px: 640
height_px: 480
# APPROXIMATE field of view: 57 x 43 deg as commonly quoted (fx = 589 px from 57 deg; Khoshelham
# & Elberink calibrate about 580 px); a unit's own calibration differs.
hfov_deg: 57.0
vfov_deg: 43.0
# Operating range 0.8-4.0 m (Microsoft's default mode; BlenSor's Kinect uses the same).
depth_min_m: 0.8
depth_max_m: 4.0
# Nguyen et al.'s noise: axial sigma_z = 0.0012 + 0.0019 (z - 0.4)^2 m (plus a steep-angle term
# above 60 deg), lateral 0.8 px (more at grazing incidence). model: redwood applies Open3D's
# DepthNoiseSimulator instead (with distortion_model_path: Redwood's dist-model.txt, not shipped).
principle:
  kind: structured_light
  model: nguyen
