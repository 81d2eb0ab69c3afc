Hooke:
  Time Integration:
    Number of Steps: 3.5
