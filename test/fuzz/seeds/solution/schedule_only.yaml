schedule:
  a: [{x: 0, y: 0, t: 0}]
