# mir100_vs_jackal.yaml with a required clearance: each AGV keeps 5 cm (its localisation and
# tracking error), so every answer keeps the two real meshes at least 10 cm apart, and the
# report gives the clearance achieved next to the 0.1 m required.
collmap: 1
servo_period: 0.01
padding: 0.05               # m, every body's padding unless it gives its own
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
