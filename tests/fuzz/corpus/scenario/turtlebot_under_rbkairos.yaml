# A TurtleBot3 Burger (14 cm tall, mesh in millimetres) drives on a spline under the open deck of
# a passing Robotnik RB-KAIROS base frame, between its legs. The frame is non-convex: its bounding
# box covers the TurtleBot, its mesh does not, and the map must show the pass as free.
collmap: 1
servo_period: 0.01
robots:
  - name: rbkairos
    shape: {type: mesh, file: ../meshes/rbkairos_frames.stl}
    path: {type: line, points: [[-1.5, 0], [1.5, 0]]}
    profile: {type: trapezoidal, vmax: 0.1, accel: 0.5}
  - name: turtlebot
    shape: {type: mesh, file: ../meshes/turtlebot3_burger_base.stl, scale: 0.001}
    path: {type: spline, points: [[0.05, -1.6], [-0.05, -0.6], [0.05, 0.6], [-0.05, 1.6]]}
    profile: {type: trapezoidal, vmax: 0.22, accel: 0.5, start_delay: 7.6}
    heading: {mode: tangent}
