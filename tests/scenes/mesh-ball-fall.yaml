# Example 10's tetrahedral ball in free fall (tests/tools/check_mesh.py): no ground, no
# damping, so the ball translates rigidly and its momentum is its lumped mass times g t.
Hooke:
  Scene:
    Mesh File: ../../examples/10-mesh-ball/ball.vtk
    Mesh Density: 1000
    Uniform Spring Stiffness: 3000
    Effects:
      Gravity: {}
  Time Integration:
    Time Step: 0.002
    Number of Steps: 4
  Output:
    VTK Every: 1
