Linear Solver:
  Preconditioner Type: Ifpack2
  Preconditioner Types:
    Ifpack2:
      Prec Type: RELAXATIONX
