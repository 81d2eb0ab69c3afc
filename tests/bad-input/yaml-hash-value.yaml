Hooke:
  Output:
    Positions File: run#1.txt
