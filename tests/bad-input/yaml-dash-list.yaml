Hooke:
  Scene:
    Effects:
      Pinned Nodes:
        Nodes:
          - 0
          - 1
