# The smallest valid scenario: everything optional is left out.
collmap: 1
robots:
  - name: only
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[0, 0], [1, 0]]}
    profile: {vmax: 1, accel: 0.5}
