Hooke:
  Scene:
    Effects:
      Gravity:
        Acceleration: [0, 0, true]
