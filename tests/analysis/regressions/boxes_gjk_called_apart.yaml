# Two boxes crossing on straight lines under tangent heading: FCL 0.7's GJK called some of their
# overlapping placements up to 0.1 m apart, and the region once missed 7 cm at t = 5.48 s.
collmap: 1
servo_period: 0.02
robots:
  - name: r1
    shape: {type: box, size: [0.8909, 0.2504, 1.0]}
    path: {type: line, points: [[2.7207, -1.2643], [-2.2228, 0.8448]]}
    profile: {type: trapezoidal, vmax: 0.829, accel: 0.32}
    heading: {mode: tangent}
  - name: r2
    shape: {type: box, size: [0.3253, 0.4414, 1.0]}
    path: {type: line, points: [[-0.8716, 1.3799], [1.1342, -1.506]]}
    profile: {type: trapezoidal, vmax: 0.691, accel: 1.593, start_delay: 2.039}
    heading: {mode: tangent}
