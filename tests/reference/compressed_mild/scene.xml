<!-- Reference case 'compressed_mild' (see README-cases.md): compressed and stretched links, at rest. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.06"/>
    <Parameter name="Number of Steps" type="int" value="4"/>
  </ParameterList>
</ParameterList>
