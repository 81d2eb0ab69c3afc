Hooke:
  Scene:
    Effects:
      Pinned Nodes: {Nodes: [5, true]}
