<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="three.vertex"/>
    <Parameter name="Spring File" type="string" value="out-of-range.spring"/>
  </ParameterList>
</ParameterList>
