Hooke:
  Scene:
    Node Mass: 1.0
    Node Mass: 2.0
