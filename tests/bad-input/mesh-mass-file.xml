<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="good.obj"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="10"/>
    <Parameter name="Mesh Density" type="double" value="2"/>
    <Parameter name="Mass File" type="string" value="four.mass"/>
  </ParameterList>
</ParameterList>
