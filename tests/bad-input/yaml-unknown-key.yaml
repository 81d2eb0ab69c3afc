Hooke:
  Output:
    VTK Evry: 3
