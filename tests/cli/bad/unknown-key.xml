<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="three.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Stepp" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>
