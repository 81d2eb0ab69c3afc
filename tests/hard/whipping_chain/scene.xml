<!-- Hard case 'whipping_chain' (tests/hard/README.md), written by hand: a 10^4-node chain,
     10 m long and stiff (S = 1e7, node mass 0.02), falling from a pinned end under gravity at
     224 x the explicit limit. Its Krylov solves stop at their cap; Newton then reaches the
     residual's round-off and only an exact direction lets it stop. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Chain"/>
      <Parameter name="Nodes X" type="int" value="10000"/>
      <Parameter name="Spacing" type="double" value="0.001"/>
      <Parameter name="Stiffness" type="double" value="1e7"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.02"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.01"/>
    <Parameter name="Number of Steps" type="int" value="3"/>
  </ParameterList>
</ParameterList>
