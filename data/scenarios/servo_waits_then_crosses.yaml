# A low robot on a servo profile given as input: it waits 2 s, then crosses the high robot's path
# at 1 m/s exactly when the high robot passes (t = 3.5 s), and arrives at 5.0 s. Every method
# starts from this timing: the minimal delay is 0.7 s (arrival 5.7 s), the four translations
# 0.3 + sqrt(0.1125) = 0.635 m, the optimal one 0.45 m (tests/analysis/own_timing_test.cpp).
collmap: 1
servo_period: 0.1
robots:
  - name: high
    shape: {type: disc, radius: 0.2}
    path: {type: line, points: [[-3, 0], [3, 0]]}
    profile: {type: trapezoidal, vmax: 1, accel: 2, start_delay: 0.25}
    heading: {mode: fixed, yaw_deg: 0}
  - name: low
    shape: {type: disc, radius: 0.25}
    path: {type: line, points: [[0, -1.25], [0, 1.25]]}
    profile: {type: servo, vmax: 1, accel: 2, period: 0.5,
              s: [0, 0, 0, 0, 0, 0.25, 0.75, 1.25, 1.75, 2.25, 2.5],
              v: [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 0]}
    heading: {mode: fixed, yaw_deg: 0}
