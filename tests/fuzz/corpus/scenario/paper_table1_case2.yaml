# Paper Table 1: robot 2 translated as in case 2 (collision-free).
# The paper's simulation (Section 4, Table 1), converted from the simulator's pixels to metres with
# 1 px = 4.36 m / 432.2 px (robot 1 travels 4.36 m). Both robots are discs of radius 0.3 m with
# vmax 1.5 m/s and accel 0.4 m/s^2; servo period 0.01 s.
collmap: 1
servo_period: 0.01
robots:
  - name: r1
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[2.037760, 1.210551], [5.205368, 4.206664]]}
    profile: {type: trapezoidal, vmax: 1.5, accel: 0.4, start_delay: 0.0}
  - name: r2
    shape: {type: disc, radius: 0.3}
    path: {type: line, points: [[1.240814, 3.318926], [4.357982, 0.211846]]}
    profile: {type: trapezoidal, vmax: 1.5, accel: 0.4, start_delay: 0.0}
