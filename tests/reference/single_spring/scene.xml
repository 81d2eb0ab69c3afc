<!-- Reference case 'single_spring' (see README-cases.md and scene.json). -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Velocity File" type="string" value="net.velocity"/>
    <Parameter name="Node Mass" type="double" value="2.0"/>
    <ParameterList name="Effects">
      <ParameterList name="Pinned Nodes">
        <Parameter name="File" type="string" value="fixed.txt"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.02"/>
    <Parameter name="Number of Steps" type="int" value="80"/>
  </ParameterList>
</ParameterList>
