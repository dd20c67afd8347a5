# A Velodyne VLP-16 on a tripod in a street of the Delft block (tests/data/delft.obj, CityJSON
# from the cjio repository, RD New coordinates: x about 8.5e4 m, y about 4.5e5 m), 1.8 m above the
# road, at two spots 20 m apart along the street. World-frame LAS keeps the national-grid
# coordinates at millimetre precision (float64 x, y, z; LAS offset at the sensor).
#
#   sensorsim run configs/jobs/delft_vlp16.yaml
scene: ../../tests/data/delft.obj
sensors:
  - velodyne_vlp16
poses:
  # Road surface there is at z = 0.46 m (NAP); the sensor stands 1.8 m above it.
  - [84927.82, 447597.52, 2.264]
  - [84923.51, 447602.11, 2.272]
output: out/delft/{sensor}_{frame:04d}.las
seed: 0
frame: world
fields: [range, geometry_id]
