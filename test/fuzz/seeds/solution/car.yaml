status: solved
schedule:
  c0:
    - {x: 10, y: 10, t: 0, theta: 0, curvature: 0.1, gear: forward}
    - {x: 20, y: 20, t: 15.707963267948966, theta: 1.5707963267948966, curvature: 0, gear: stop}
    - {x: 20, y: 20, t: 16, theta: 1.5707963267948966, curvature: -0, gear: reverse}
    - {x: 20, y: 15, t: 21, theta: 1.5707963267948966}
