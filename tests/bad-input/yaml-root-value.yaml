Hooke: 5
