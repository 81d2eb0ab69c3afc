<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Structures">
      <ParameterList name="left/arm">
        <Parameter name="Vertex File" type="string" value="good.vertex"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
