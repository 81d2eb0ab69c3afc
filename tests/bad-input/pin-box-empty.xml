<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="good.obj"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="10"/>
    <ParameterList name="Effects">
      <ParameterList name="Pinned Nodes">
        <Parameter name="Box" type="Array(double)" value="{2, 2, 2, 3, 3, 3}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
