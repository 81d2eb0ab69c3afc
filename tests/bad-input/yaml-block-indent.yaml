Hooke:
  Output:
    VTK Name: |
      frames
     Summary File: s.json
