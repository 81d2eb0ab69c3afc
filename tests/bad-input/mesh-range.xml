<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="range.vtk"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="10"/>
  </ParameterList>
</ParameterList>
