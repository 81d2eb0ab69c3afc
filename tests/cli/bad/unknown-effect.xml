<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="three.vertex"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravityy"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
