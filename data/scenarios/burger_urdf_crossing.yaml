# A TurtleBot3 Burger read from its published URDF (data/robots/turtlebot3_description, laid out
# as a ROS package): its body is the union of the URDF's collision elements (base box, wheels,
# caster, lidar) with the wheels' joints at 0. It crosses the path of a disc robot, which has
# the higher priority, and drives past a crate.
collmap: 1
servo_period: 0.01
robots:
  - name: disc
    shape: {type: disc, radius: 0.15, height: 0.4}
    path: {type: line, points: [[-1.0, 0.0], [1.0, 0.0]]}
    profile: {type: trapezoidal, vmax: 0.2, accel: 0.5}
  - name: burger
    shape: {type: urdf, file: ../robots/turtlebot3_description/urdf/turtlebot3_burger.urdf,
            link: base_footprint, package_paths: [../robots]}
    path: {type: line, points: [[0.0, -1.0], [0.0, 1.0]]}
    profile: {type: trapezoidal, vmax: 0.22, accel: 0.5}
    heading: {mode: tangent}
obstacles:
  - {name: crate, shape: {type: box, size: [0.3, 0.3, 0.3]}, position: [0.35, 0.6]}
