Hooke:
  Time Integration:
    Time Step: .nan
