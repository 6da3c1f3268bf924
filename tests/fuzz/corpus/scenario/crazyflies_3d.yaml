# Two Crazyflie 2 quadrotors on 3-D paths: a cubic Bezier climb (COLLADA model, Z-up, parts in
# child nodes) and a descending spline (Wavefront OBJ model with propellers). They meet in the air.
collmap: 1
servo_period: 0.01
robots:
  - name: cf_a
    shape: {type: mesh, file: ../meshes/crazyflie_cf2_assembly.dae}
    path: {type: bezier, points: [[0, 0, 0.5], [0.6, 0.2, 0.8], [1.2, 0.6, 1.1], [2.0, 1.0, 1.2]]}
    profile: {type: trapezoidal, vmax: 0.8, accel: 1.0}
    heading: {mode: tangent}
  - name: cf_b
    shape: {type: mesh, file: ../meshes/cf.obj}
    path: {type: spline, points: [[2.0, 0.0, 1.3], [1.4, 0.3, 1.0], [0.8, 0.7, 0.8], [0.2, 1.2, 0.6]]}
    profile: {type: trapezoidal, vmax: 0.8, accel: 1.0}
    heading: {mode: tangent}
