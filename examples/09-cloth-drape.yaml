%YAML 1.1
---
# Example 02's cloth drape written in YAML, as Peridigm and Albany users write their inputs:
# the same keys, the same validation and messages (file and line), the same results to the
# last bit (ctest -R yaml.same-as-xml).
#   hooke examples/09-cloth-drape.yaml
# Teuchos's YAML: one top-level key (any name) holds the lists; indent with spaces; 5 is an
# integer, 5.0 a number (Hooke takes either where a number belongs), '5' text.
Hooke:
  Scene:
    Generator:
      Type: Cloth
      Nodes X: 30
      Nodes Y: 30
      Spacing: 0.04
      Stiffness: 2000
      Diagonal Stiffness: 800
    Node Mass: 0.001
    Effects:
      Gravity: {}
      Pinned Nodes:
        # the two corners of the edge y = 0: node ids run x fastest
        Nodes: [0, 29]
      Dashpots:
        Damping: 0.01
  Time Integration:
    # compressed springs make the exact tangent indefinite when dt is large
    Time Step: 0.0025
    Number of Steps: 200
  Output:
    VTK Every: 20
...
