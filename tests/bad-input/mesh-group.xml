<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="good.obj"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="10"/>
    <ParameterList name="Effects">
      <ParameterList name="Pinned Nodes">
        <Parameter name="Mesh Groups" type="Array(string)" value="{edge}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
