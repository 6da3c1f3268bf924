# A thin box (1.66 m by 5 cm) under tangent heading on a polyline crossing a disc: at a corner
# the builder once took the previous segment's heading, and the region missed 0.12 m at t = 4.0 s.
collmap: 1
servo_period: 0.2
robots:
  - name: r1
    shape: {type: disc, radius: 0.2664}
    path: {type: polyline, points: [[-1.516, -1.378], [-0.3098, -0.8367], [-0.6877, -0.4154], [-0.373, -0.4347], [-0.0822, -0.6961], [0.0884, -0.1933], [0.047, -0.1262], [0.263, -0.048], [0.4648, 0.0425], [0.3854, 0.5246], [0.9282, 0.5798], [0.6479, 1.2841], [1.4076, 1.4311]]}
    profile: {type: trapezoidal, vmax: 1.199, accel: 2.341}
    heading: {mode: fixed, yaw_deg: 16.08}
  - name: r2
    shape: {type: box, size: [1.6573, 0.0501, 1.0]}
    path: {type: polyline, points: [[2.1894, -0.7714], [0.5794, -0.5056], [0.6471, -0.3311], [0.314, 0.6537], [0.3002, 0.7814], [0.2037, 0.6576], [-0.8757, 0.7554], [-1.6383, 1.365]]}
    profile: {type: trapezoidal, vmax: 1.069, accel: 2.973, start_delay: 2.15}
    heading: {mode: tangent}
