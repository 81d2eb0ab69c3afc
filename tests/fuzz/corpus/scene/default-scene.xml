<!-- Hooke's default scene: a 16 x 16 x 16 lattice of springs (4096 nodes, axis and face-diagonal
     links), its nodes jittered at random so the springs start out of balance, left free to
     ring down. Springs only: no pins, no gravity. Runs in seconds on one core.
       hooke                        # this scene
       mpirun -np 2 hooke           # the same on two MPI ranks -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Lattice"/>
      <Parameter name="Nodes X" type="int" value="16"/>
      <Parameter name="Nodes Y" type="int" value="16"/>
      <Parameter name="Nodes Z" type="int" value="16"/>
      <Parameter name="Spacing" type="double" value="0.1"/>
      <Parameter name="Stiffness" type="double" value="200"/>
      <Parameter name="Diagonal Stiffness" type="double" value="100"/>
      <Parameter name="Position Jitter" type="double" value="0.1"/>
      <Parameter name="Seed" type="int" value="7"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Method" type="string" value="Backward Euler"/>
    <Parameter name="Time Step" type="double" value="0.005"/>
    <Parameter name="Number of Steps" type="int" value="40"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="10"/>
  </ParameterList>
</ParameterList>
