Hooke:
  Output:
    VTK Name: >
      fold
      ed
