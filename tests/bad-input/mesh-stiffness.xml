<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="good.obj"/>
  </ParameterList>
</ParameterList>
