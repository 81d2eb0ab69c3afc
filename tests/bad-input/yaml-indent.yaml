%YAML 1.1
---
Hooke:
  Scene:
    Node Mass: 1.0
   Dimension: 3
...
