collmap: 1
# Scenario 11 of tests/analysis/independent_check_test.cpp (box vs polygon prism, tangent heading):
# build_general_region must not apply a proof of freedom across a polyline corner here.
servo_period: 0.05
tolerance: 1.0e-06
robots:  # priority order: first = highest
  - name: h
    shape: {type: box, size: [0.2519643649049079, 0.3169705576826421, 0.8405007633528232]}
    path: {type: line, points: [[-0.9569493392802568, -0.9992900431920444], [0.904983139257618, 1.2766749144855234]]}
    profile: {type: trapezoidal, vmax: 1.424421852555127, accel: 0.5583360502966689, start_delay: 0.8508525820086521}
    heading: {mode: tangent}
  - name: l
    shape: {type: polygon, points: [[0.06963099481992863, 0.25080934539829136], [-0.1823917672115016, 0.1857068831039866], [-0.2520227620314303, -0.06510246229430476], [-0.06963099481992865, -0.25080934539829136], [0.1823917672115016, -0.1857068831039866], [0.2520227620314303, 0.06510246229430484]], height: 0.6395611080539496}
    path: {type: polyline, points: [[0.3503917618201293, -1.6909381456401413], [0.12228640127054974, 0.1130204599052298], [-0.7004826454811218, 1.510895023427511]]}
    profile: {type: trapezoidal, vmax: 1.0982384846817133, accel: 1.3558541058862363, start_delay: 0.4638685841935932}
    heading: {mode: tangent}
obstacles: []
