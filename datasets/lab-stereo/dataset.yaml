# HomingLab native dataset (see datasets/README.md in the HomingLab sources).
format: hominglab-dataset
format_version: 1
name: lab-stereo
description: simulated in world 'lab' by hominglab-cli simulate, seed 1
imu_convention: ry-rx
layout:
  type: grid
  origin_m: [-1, -1]
  spacing_m: [1, 1]
  size: [3, 3]
sonar:
  angles_deg: [90, 50, 30, 10, -10, -30, -50, -90, -90, -130, -150, -170, 170, 150, 130, 90]
  half_beam_deg: 15
  max_range_m: 5
views:
  - name: strip
    kind: stereo-strip
    mount: {position_m: [0, 0, 0.4], pan_deg: 0, tilt_deg: 0}
    depth: {encoding: depth16, scale_m: 0.001}
    sub_images:
      - {pan_deg: 102, width: 160, height: 120, fx: 123.18919710516663, fy: 123.18919710516663, cx: 79.5, cy: 59.5}
      - {pan_deg: 51, width: 160, height: 120, fx: 123.18919710516663, fy: 123.18919710516663, cx: 79.5, cy: 59.5}
      - {pan_deg: 0, width: 160, height: 120, fx: 123.18919710516663, fy: 123.18919710516663, cx: 79.5, cy: 59.5}
      - {pan_deg: -51, width: 160, height: 120, fx: 123.18919710516663, fy: 123.18919710516663, cx: 79.5, cy: 59.5}
      - {pan_deg: -102, width: 160, height: 120, fx: 123.18919710516663, fy: 123.18919710516663, cx: 79.5, cy: 59.5}
