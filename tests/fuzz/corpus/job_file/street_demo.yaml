# A car driving down the built-in street canyon at 10 m/s for half a second, with a roof-mounted
# Velodyne VLP-16 and a forward-looking depth camera. The scene is generated (seeded), so this job
# runs on a fresh install with nothing downloaded:
#
#   sensorsim run configs/jobs/street_demo.yaml
#
# writes out/street_demo/velodyne_vlp16_0000.pcd .. _0004.pcd (one 10 Hz rotation each, with the
# motion distortion of the moving car) and out/street_demo/azure_kinect_nfov_0000.exr .. _0004.exr
# (z-depth images, NaN where the camera sees nothing).
scene: builtin:street
sensors:
  - velodyne_vlp16
  - sensor: azure_kinect_nfov
    output: out/street_demo/{sensor}_{frame:04d}.exr
trajectory:
  # The street runs along x; the right-hand lane is y = -2.2. Roof height 1.97 m above the road.
  poses:
    - {time_s: 0.0, position: [-2.5, -2.2, 1.97]}
    - {time_s: 0.5, position: [2.5, -2.2, 1.97]}
  # A frame every 0.1 s for both sensors: one VLP-16 rotation (10 Hz) each, and a 10 fps camera.
  frame_period_s: 0.1
  max_frames: 5
output: out/street_demo/{sensor}_{frame:04d}.pcd
seed: 0
frame: sensor
fields: [range]
