collmap: 1
robots:
  - name: r1
    shape:
      type: disc
      radus: 0.3
    path: {type: line, points: [[0, 0], [1, 0]]}
    profile: {vmax: 1, accel: 0.5}
