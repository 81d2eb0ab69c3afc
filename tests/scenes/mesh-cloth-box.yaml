# Example 11's triangle cloth, held along y = 0 by a Pinned Nodes Box (tests/tools/check_mesh.py).
Hooke:
  Scene:
    Mesh File: ../../examples/11-mesh-cloth/cloth.obj
    Mesh Density: 0.2
    Uniform Spring Stiffness: 500
    Effects:
      Gravity: {}
      Pinned Nodes:
        Box: [-1, -0.001, -1, 1, 0.001, 1]
  Time Integration:
    Time Step: 0.0025
    Number of Steps: 3
  Output:
    VTK Every: 1
