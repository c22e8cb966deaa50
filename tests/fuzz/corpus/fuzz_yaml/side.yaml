intrinsics: {width: 16, height: 12, fx: 14, fy: 14, cx: 7.5, cy: 5.5}
depth_encoding: {encoding: disparity16, scale_px: 0.0625, baseline_m: 0.1, focal_px: 14}
spacing_m: [0.3, 0.5]
K: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
flag: 1
