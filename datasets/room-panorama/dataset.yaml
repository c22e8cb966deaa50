# HomingLab native dataset (see datasets/README.md in the HomingLab sources).
format: hominglab-dataset
format_version: 1
name: room-panorama
description: simulated in world 'room-grid' by hominglab-cli simulate, seed 1
imu_convention: ry-rx
layout:
  type: grid
  origin_m: [-1.35, -2.4]
  spacing_m: [0.3, 0.3]
  size: [10, 17]
sonar:
  angles_deg: [90, 50, 30, 10, -10, -30, -50, -90, -90, -130, -150, -170, 170, 150, 130, 90]
  half_beam_deg: 15
  max_range_m: 5
views:
  - name: pano
    kind: panorama
    mount: {position_m: [0, 0, 0.4], pan_deg: 0, tilt_deg: 0}
    depth: {encoding: none}
    width: 288
    height: 60
    azimuth_left_deg: 180
    clockwise: true
    elevation: {model: linear, top_deg: 30, bottom_deg: -30}
