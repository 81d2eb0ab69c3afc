Hooke:
  Scene:
    Node Mass: 1.0
Time Integration:
  Time Step: 0.1
