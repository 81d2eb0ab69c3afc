Scene:
  Node Mass: 1.0
