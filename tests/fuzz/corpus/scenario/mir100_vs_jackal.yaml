# A MiR100 AGV (higher priority) and a Clearpath Jackal cross at right angles; both are the
# robots' real meshes (data/meshes/PROVENANCE.md), checked with FCL distance queries.
collmap: 1
servo_period: 0.01
robots:
  - name: mir100
    shape: {type: mesh, file: ../meshes/mir100_base_collision.stl, offset: [0.037646, 0, 0]}
    path: {type: line, points: [[0, 0], [6, 0]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
  - name: jackal
    # The Jackal's mesh is Y-up: its URDF turns it by rpy (90, 0, 90) deg and lowers it 6.55 cm.
    shape: {type: mesh, file: ../meshes/jackal_base.stl, rpy_deg: [90, 0, 90], offset: [0, 0, -0.0655]}
    path: {type: line, points: [[3.2, -2.5], [3.2, 2.5]]}
    profile: {type: trapezoidal, vmax: 1.0, accel: 0.5}
    heading: {mode: tangent}
