# A closed corridor 0.9 m wide with a passing bay (x 2..4 m, up to y = 1.4 m). The high robot h
# drives head-on from (10, 0) to (0, 0), slowly; the low robot l must go from (0, 0) to (10, 0).
# Every translation of l's straight path meets a wall or h, no delay helps (h parks on l's start)
# and neither does a speed reduction: only the OMPL space-time fallback, dodging into the bay
# while h passes, resolves it. `collmap analyze` and `collmap plan` use it.
collmap: 1
servo_period: 0.01
workspace: {min: [-0.5, -0.45], max: [10.5, 1.4]}
robots:
  - name: h
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[10, 0], [0, 0]]}
    profile: {type: trapezoidal, vmax: 0.5, accel: 0.5}
  - name: l
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[0, 0], [10, 0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 1.0}
    limits: {max_delay: 60, max_translation: 3}
obstacles:
  - name: floor_wall
    shape: {type: box, size: [18, 3.55, 1]}
    position: [5, -2.225]
  - name: left_end
    shape: {type: box, size: [3.5, 8, 1]}
    position: [-2.25, 0]
  - name: right_end
    shape: {type: box, size: [3.5, 8, 1]}
    position: [12.25, 0]
  - name: upper_left
    shape: {type: box, size: [2.5, 3.55, 1]}
    position: [0.75, 2.225]
  - name: upper_right
    shape: {type: box, size: [6.5, 3.55, 1]}
    position: [7.25, 2.225]
  - name: bay_roof
    shape: {type: box, size: [2, 2.6, 1]}
    position: [3, 2.7]
