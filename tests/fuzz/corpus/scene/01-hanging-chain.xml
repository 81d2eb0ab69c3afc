<!-- A hanging chain: 40 nodes, straight and horizontal at the start, swinging down about its
     pinned end under gravity (large rotations of every link).
       hooke examples/01-hanging-chain.xml
     Effects: Gravity, Pinned Nodes. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Chain"/>
      <Parameter name="Nodes X" type="int" value="40"/>
      <Parameter name="Spacing" type="double" value="0.05"/>
      <Parameter name="Stiffness" type="double" value="5000"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.02"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.004"/>
    <Parameter name="Number of Steps" type="int" value="250"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="10"/>
  </ParameterList>
</ParameterList>
