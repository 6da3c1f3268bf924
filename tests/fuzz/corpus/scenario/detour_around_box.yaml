# A disc robot takes a polyline detour around a static box; a second robot of higher priority
# crosses the detour. The box's intervals are time-invariant and join every sample's region.
collmap: 1
servo_period: 0.01
robots:
  - name: crosser
    shape: {type: box, size: [0.6, 0.4, 0.5]}
    path: {type: line, points: [[3.0, -3.0], [3.0, 3.0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
  - name: detour
    shape: {type: disc, radius: 0.25, height: 0.5}
    path: {type: polyline, points: [[0, 0], [1.5, 0], [2.2, 1.2], [3.8, 1.2], [4.5, 0], [6, 0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
obstacles:
  - name: crate
    shape: {type: box, size: [1.0, 1.0, 1.0]}
    position: [3.0, -0.2]
