# HomingLab native dataset (see datasets/README.md in the HomingLab sources).
format: hominglab-dataset
format_version: 1
name: simseed
description: simulated in world 'lab' by hominglab-cli simulate, seed 1
imu_convention: ry-rx
layout:
  type: grid
  origin_m: [-0.25, 0]
  spacing_m: [0.5, 0.5]
  size: [2, 1]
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
      - {pan_deg: 102, width: 16, height: 12, fx: 12.318919710516662, fy: 12.318919710516662, cx: 7.5, cy: 5.5}
      - {pan_deg: 51, width: 16, height: 12, fx: 12.318919710516662, fy: 12.318919710516662, cx: 7.5, cy: 5.5}
      - {pan_deg: 0, width: 16, height: 12, fx: 12.318919710516662, fy: 12.318919710516662, cx: 7.5, cy: 5.5}
      - {pan_deg: -51, width: 16, height: 12, fx: 12.318919710516662, fy: 12.318919710516662, cx: 7.5, cy: 5.5}
      - {pan_deg: -102, width: 16, height: 12, fx: 12.318919710516662, fy: 12.318919710516662, cx: 7.5, cy: 5.5}
  - name: pano
    kind: panorama
    mount: {position_m: [0, 0, 0.4], pan_deg: 0, tilt_deg: 0}
    depth: {encoding: depth16, scale_m: 0.001}
    width: 36
    height: 8
    azimuth_left_deg: 180
    clockwise: true
    elevation: {model: linear, top_deg: 30, bottom_deg: -30}
  - name: rgbd
    kind: rgbd
    mount: {position_m: [0, 0, 0.4], pan_deg: 0, tilt_deg: 0}
    depth: {encoding: depth16, scale_m: 0.001}
    intrinsics: {width: 16, height: 12, fx: 13.85640646055102, fy: 13.85640646055102, cx: 7.5, cy: 5.5}
  - name: omni
    kind: omni-raw
    mount: {position_m: [0, 0, 0.4], pan_deg: 0, tilt_deg: 0}
    depth: {encoding: depth16, scale_m: 0.001}
    width: 32
    height: 32
    centre_px: [15.5, 15.5]
    r_inner_px: 3.2
    r_outer_px: 15.36
    elevation: {model: polynomial, coefficients_deg: [-41.8005540166, 3.42797783934, 0.0811547783934]}
