<!-- Reference case 'dashpot_beam' (see README-cases.md and scene.json). -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="0.02"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0, 0, -9.81}"/>
      </ParameterList>
      <ParameterList name="Pinned Nodes">
        <Parameter name="File" type="string" value="fixed.txt"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.5"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.004"/>
    <Parameter name="Number of Steps" type="int" value="150"/>
  </ParameterList>
</ParameterList>
