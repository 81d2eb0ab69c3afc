Hooke:
  Scene:
    Effects:
      Pinned Nodes:
        Nodes: []
