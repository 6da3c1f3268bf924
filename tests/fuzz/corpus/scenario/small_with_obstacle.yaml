collmap: 1
servo_period: 0.25
robots:
  - name: r1
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[-1, 0], [1, 0]]}
    profile: {vmax: 1, accel: 1}
  - name: r2
    shape: {type: box, size: [0.4, 0.3, 1]}
    path: {type: polyline, points: [[0, -1], [0.1, 0], [0, 1]]}
    profile: {vmax: 1, accel: 1}
    heading: {mode: tangent}
obstacles:
  - {name: post, shape: {type: disc, radius: 0.1}, position: [1.5, 1.5]}
