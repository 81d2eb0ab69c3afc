<!-- Every effect at once on a 6 x 6 x 6 lattice: the scene of the 1-rank against 2-rank test. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Nodes X" type="int" value="6"/>
      <Parameter name="Nodes Y" type="int" value="6"/>
      <Parameter name="Nodes Z" type="int" value="6"/>
      <Parameter name="Spacing" type="double" value="0.1"/>
      <Parameter name="Stiffness" type="double" value="300"/>
      <Parameter name="Diagonal Stiffness" type="double" value="150"/>
      <Parameter name="Rest Length Factor" type="double" value="0.95"/>
      <Parameter name="Position Jitter" type="double" value="0.05"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.01"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <Parameter name="File" type="string" value="lattice.anchor"/>
      </ParameterList>
      <ParameterList name="Point Loads">
        <Parameter name="File" type="string" value="lattice.loads"/>
        <Parameter name="Ramp Time" type="double" value="0.05"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.05"/>
      </ParameterList>
      <ParameterList name="Target Points">
        <Parameter name="File" type="string" value="lattice.target"/>
      </ParameterList>
      <ParameterList name="Ground">
        <Parameter name="Offset" type="double" value="-0.02"/>
        <Parameter name="Stiffness" type="double" value="2000"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.005"/>
    <Parameter name="Number of Steps" type="int" value="30"/>
  </ParameterList>
</ParameterList>
