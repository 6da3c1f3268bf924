collmap: 1
robots:
  - name: r1
    shape: {type: disc, radius: 0.3}
    path:
      type: bezier
      points: [[0, 0], [1, 1], [2, 0]]
    profile: {vmax: 1, accel: 0.5}
