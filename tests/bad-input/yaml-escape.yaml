Hooke:
  Output:
    Positions File: "p\tq.txt"
