<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="short.vertex"/>
    <Parameter name="Spring File" type="string" value="empty.spring"/>
  </ParameterList>
</ParameterList>
