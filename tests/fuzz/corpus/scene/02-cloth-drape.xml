<!-- A cloth drape: a 30 x 30 sheet with structural and shear springs, pinned at two corners,
     falling under gravity, lightly damped along every link.
       hooke examples/02-cloth-drape.xml
     Effects: Gravity, Pinned Nodes, Dashpots. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Cloth"/>
      <Parameter name="Nodes X" type="int" value="30"/>
      <Parameter name="Nodes Y" type="int" value="30"/>
      <Parameter name="Spacing" type="double" value="0.04"/>
      <Parameter name="Stiffness" type="double" value="2000"/>
      <Parameter name="Diagonal Stiffness" type="double" value="800"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.001"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <!-- the two corners of the edge y = 0: node ids run x fastest -->
        <Parameter name="Nodes" type="Array(int)" value="{0, 29}"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.01"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <!-- A sheet without bending stiffness buckles as it drapes; compressed springs make the
         exact tangent indefinite when dt is large, so the step is kept at 2.5 ms. -->
    <Parameter name="Time Step" type="double" value="0.0025"/>
    <Parameter name="Number of Steps" type="int" value="200"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="20"/>
  </ParameterList>
</ParameterList>
