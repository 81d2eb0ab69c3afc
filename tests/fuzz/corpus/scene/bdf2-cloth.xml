<!-- Reference case 'bdf2_cloth' (see README-cases.md and scene.json): BDF2, its first step backward Euler. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="0.0055555555555555558"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0, 0, -9.81}"/>
      </ParameterList>
      <ParameterList name="Pinned Nodes">
        <Parameter name="File" type="string" value="fixed.txt"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Method" type="string" value="BDF2"/>
    <Parameter name="Time Step" type="double" value="0.008"/>
    <Parameter name="Number of Steps" type="int" value="40"/>
  </ParameterList>
</ParameterList>
