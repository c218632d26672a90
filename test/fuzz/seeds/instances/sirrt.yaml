agentNum: 3
goalPoints:
- - 35.5
  - 4.25
- - 5
  - 35
- - 20
  - 36
obstacles:
- center:
  - 20
  - 20
  radius: 3.5
- center:
  - 10
  - 30
  width: 4
  height: 2
- center:
  - 30
  - 12
  radius: 1.25
startPoints:
- - 4.5
  - 4.5
- - 35
  - 35
- - 20
  - 4
