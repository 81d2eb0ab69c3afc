<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="good.obj"/>
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="10"/>
  </ParameterList>
</ParameterList>
