<!-- A hard case: a lattice whose springs all want to be 40 % longer, released at rest with a
     large time step. The exact Newton matrix is indefinite (compressed springs have negative
     rotational stiffness), so CG with it breaks down; the default On Demand tangent redoes such
     iterations with the projected, positive definite tangent, and the energy line search keeps
     Newton going downhill. The summary counts the retries and backtracks.
       hooke examples/05-compressed-lattice.xml
     With Nonlinear Solver/Tangent = Exact and Indefinite Solver = None (two set options on the
     command line) the exact tangent is all there is: CG breaks down, the first step is cut
     into four, and the run ends with warnings saying so.
     Effects: Springs only. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Nodes X" type="int" value="8"/>
      <Parameter name="Nodes Y" type="int" value="8"/>
      <Parameter name="Nodes Z" type="int" value="8"/>
      <Parameter name="Spacing" type="double" value="0.1"/>
      <Parameter name="Stiffness" type="double" value="100"/>
      <Parameter name="Diagonal Stiffness" type="double" value="50"/>
      <Parameter name="Rest Length Factor" type="double" value="1.4"/>
      <Parameter name="Position Jitter" type="double" value="0.05"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.05"/>
    <Parameter name="Number of Steps" type="int" value="40"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="2"/>
  </ParameterList>
</ParameterList>
