# boxes_crossing: three box robots cross in an open room.
# Robot b0 drives west to east and b1 south to north; their straight lines meet
# at right angles in the middle of a 200 x 200 room, and b2's diagonal runs
# through the same point, so all three would collide there. Two square
# obstacles sit off the crossing. The robots are rectangles that point where
# they drive (heading: tangent, the default), so they turn with their paths; the
# solution's schedule gives each point's heading theta (radians).
map:
  bounds: [[0, 0], [200, 200]]
  obstacles:
    - {min: [55, 55], max: [75, 75]}
    - {min: [125, 125], max: [145, 145]}
defaults: {speed: 1, shape: {type: box, size: [16, 6]}}
agents:
  - {name: b0, start: [20, 100], goal: [180, 100]}
  - {name: b1, start: [100, 20], goal: [100, 180]}
  - {name: b2, start: [170, 30], goal: [30, 170], shape: {type: box, size: [12, 8]}}
