Hooke:
  Scene:
    Node Mass: 0
