<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Dimension" type="int" value="2"/>
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Lattice"/>
      <Parameter name="Nodes X" type="int" value="2"/>
      <Parameter name="Nodes Y" type="int" value="2"/>
      <Parameter name="Nodes Z" type="int" value="2"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
