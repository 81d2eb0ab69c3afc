<!-- IBAMR's reading rules: every departure from a strict reading is accepted and named. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="chain.vertex"/>
    <Parameter name="Spring File" type="string" value="chain.spring"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.01"/>
    <Parameter name="Number of Steps" type="int" value="2"/>
  </ParameterList>
</ParameterList>
