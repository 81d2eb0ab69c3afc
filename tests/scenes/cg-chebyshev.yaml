%YAML 1.1
---
# xml-params/linear-solver/cg-chebyshev.xml in YAML (yaml.linear-solver-file): a key holding
# ': ' is quoted.
Linear Solver:
  Linear Solver Type: Belos
  Linear Solver Types:
    Belos:
      Solver Type: Pseudo Block CG
      Solver Types:
        Pseudo Block CG:
          Convergence Tolerance: 1e-10
          Maximum Iterations: 2000
      VerboseObject:
        Verbosity Level: none
  Preconditioner Type: Ifpack2
  Preconditioner Types:
    Ifpack2:
      Prec Type: CHEBYSHEV
      Ifpack2 Settings:
        "chebyshev: degree": 3
...
