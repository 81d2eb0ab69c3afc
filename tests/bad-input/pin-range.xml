<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
    <ParameterList name="Effects">
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0, 5}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
