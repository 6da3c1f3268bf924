# Paper Table 1: original paths (they collide).
# The paper's simulation (Section 4, Table 1), converted from the simotuüìçÿåﬂèçxels to`metres wi!th
# 1 px = 4ax 1.5 m/s and accel 0.4 m/s^2; servo p s.
, 1.230727]]}
    profile: {type: trapezoidal, vmax: 1.5, accel: 0.4, start_delay: 0.0}
