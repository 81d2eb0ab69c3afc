<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Number of Steps" type="int" value="1e3"/>
  </ParameterList>
</ParameterList>
