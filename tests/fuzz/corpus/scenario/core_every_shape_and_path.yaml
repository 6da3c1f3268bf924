# A valid scenario with every shape type and every path type (tests/core/scenario_test.cpp).
collmap: 1
servo_period: 0.005
tolerance: 1.0e-5
robots:
  - name: disc_line
    shape: {type: disc, radius: 0.3, height: 0.5}
    path: {type: line, points: [[2.04, 1.21], [5.21, 4.21]]}
    profile: {type: trapezoidal, vmax: 1.5, accel: 0.4, start_delay: 0.25}
    heading: {mode: fixed, yaw_deg: 30}
  - name: box_polyline
    shape: {type: box, size: [0.8, 0.5, 0.4]}
    path: {type: polyline, points: [[0, 0], [2, 1, 0.5], [2, 1, 0.5], [4, 0]]}
    profile: {vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
  - name: sphere_spline
    shape: {type: sphere, radius: 0.25}
    path:
      type: spline
      points:
        - [0, 3, 1]
        - [1, 4, 1.5]
        - [3, 3.5, 2]
    profile: {vmax: 2, accel: 1}
  - name: cylinder_bezier
    shape: {type: cylinder, radius: 0.2, height: 1.8}
    path: {type: bezier, points: [[0, 0], [1, 2], [3, 2], [4, 0]]}
    profile: {type: trapezoidal, vmax: 0.8, accel: 0.3, start_delay: 1}
  - name: capsule_arc
    shape: {type: capsule, radius: 0.15, height: 1.2}
    path: {type: arc, center: [1, -1], radius: 2.5, start_deg: 90, end_deg: -45}
    profile: {vmax: 1.2, accel: 0.6}
    heading: {mode: fixed, yaw_deg: -12.5}
  - name: polygon_arc3d
    shape: {type: polygon, points: [[-0.4, -0.3], [0.4, -0.3], [0.5, 0.1], [0, 0.4]], height: 0.7}
    path: {type: arc, center: [0, 0, 2], radius: 1, start_deg: 0, end_deg: 270}
    profile: {vmax: 0.5, accel: 0.25}
  - name: mesh_line
    shape: {type: mesh, file: meshes/jackal_base.stl, scale: 0.001, offset: [0.1, 0, -0.05], rpy_deg: [90, 0, 180]}
    path: {type: line, points: [[-1, -1, 0], [1, 1, 0]]}
    profile: {vmax: 1, accel: 1}
obstacles:
  - name: pillar
    shape: {type: mesh, file: /opt/collmap/meshes/pillar.obj}
    position: [3, 3]
  - shape: {type: box, size: [1, 2, 3]}
    position: [-2, 0.5, 0.25]
    yaw_deg: 45
