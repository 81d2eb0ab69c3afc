<!-- Reference case 'free_floating' (see README-cases.md): per-node masses, initial velocities, springs only. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Mass File" type="string" value="net.mass"/>
    <Parameter name="Velocity File" type="string" value="net.velocity"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.02"/>
    <Parameter name="Number of Steps" type="int" value="30"/>
  </ParameterList>
</ParameterList>
