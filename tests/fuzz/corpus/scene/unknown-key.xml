<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Evry" type="int" value="3"/>
  </ParameterList>
</ParameterList>
