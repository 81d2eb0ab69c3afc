<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="good.vertex"/>
    <Parameter name="Spring File" type="string" value="good.spring"/>
    <ParameterList name="Effects">
      <ParameterList name="Beams">
        <Parameter name="File" type="string" value="zero.beam"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
