<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="0.001"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Method" type="string" value="Backward Euler"/>
    <Parameter name="Time Step" type="double" value="0.007453559924999299"/>
    <Parameter name="Number of Steps" type="int" value="3"/>
  </ParameterList>
  <ParameterList name="Nonlinear Solver">
    <Parameter name="Relative Tolerance" type="double" value="1e-10"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="hooke-output"/>
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>
</ParameterList>
