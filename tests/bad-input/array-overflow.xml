<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0, 0, -1e999}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
