# expect-key: coupling.torque
# expect-message: zastawny pitching torque is fitted for the prolate spheroid of aspect ratio 2.5
particles:
  - name: rod
    count: 10
    diameter: 1.5e-3
    length: 6.0e-3
coupling:
  torque: zastawny
