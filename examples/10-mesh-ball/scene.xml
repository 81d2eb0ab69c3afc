<!-- A tetrahedral mesh of a ball (ball.vtk, legacy VTK as ParaView, VTK or meshio write it),
     dropped onto the ground: every edge of its tetrahedra is a spring of the edge's rest
     length, every node's mass its share of the tetrahedra's volume times the density.
       hooke examples/10-mesh-ball/scene.xml
     Effects: Gravity, Ground, Dashpots. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="ball.vtk"/>
    <!-- a soft rubber ball, 10 cm in radius: 4.2 kg -->
    <Parameter name="Mesh Density" type="double" value="1000"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="3000"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Ground">
        <!-- the ball's lowest point starts 5 cm above the ground, z = 0 -->
        <Parameter name="Stiffness" type="double" value="1e5"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.5"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.002"/>
    <Parameter name="Number of Steps" type="int" value="250"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="10"/>
  </ParameterList>
</ParameterList>
