Hooke:
  Scene:
    Effects:
      Pinned Nodes #x:
        Nodes: [0]
