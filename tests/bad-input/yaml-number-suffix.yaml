Hooke:
  Time Integration:
    Time Step: 0.005abc
