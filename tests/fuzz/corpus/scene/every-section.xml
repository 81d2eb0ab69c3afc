<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Mass File" type="string" value="net.mass"/>
    <Parameter name="Velocity File" type="string" value="net.velocity"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0, -9.81, 0}"/>
      </ParameterList>
      <ParameterList name="Ground">
        <Parameter name="Normal" type="Array(double)" value="{0, 1, 0}"/>
      </ParameterList>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0, 3}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Method" type="string" value="BDF2"/>
    <Parameter name="Time Step" type="double" value="1e-3"/>
    <Parameter name="Number of Steps" type="int" value="10"/>
    <Parameter name="Maximum Step Halvings" type="int" value="2"/>
  </ParameterList>
  <ParameterList name="Nonlinear Solver">
    <Parameter name="Relative Tolerance" type="double" value="1e-9"/>
    <Parameter name="Initial Guess" type="string" value="Inertial Predictor"/>
    <ParameterList name="NOX">
      <ParameterList name="Line Search">
        <Parameter name="Method" type="string" value="Backtrack"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Linear Solver Type" type="string" value="Belos"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="2"/>
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>
  <ParameterList name="Checkpoint">
    <Parameter name="Every" type="int" value="5"/>
    <Parameter name="Every Seconds" type="double" value="30"/>
    <Parameter name="File" type="string" value="run.hkp"/>
  </ParameterList>
</ParameterList>
