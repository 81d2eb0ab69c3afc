<!-- A soft 10 x 10 x 10 lattice dropped from 5 cm onto rigid ground, bouncing and settling.
       hooke examples/03-lattice-on-ground.xml
       mpirun -np 2 hooke examples/03-lattice-on-ground.xml
     Effects: Gravity, Ground, Dashpots. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Nodes X" type="int" value="10"/>
      <Parameter name="Nodes Y" type="int" value="10"/>
      <Parameter name="Nodes Z" type="int" value="10"/>
      <Parameter name="Spacing" type="double" value="0.02"/>
      <Parameter name="Stiffness" type="double" value="400"/>
      <Parameter name="Diagonal Stiffness" type="double" value="200"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.001"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Ground">
        <!-- the lattice's lowest layer starts at z = 0; the ground is 5 cm below it -->
        <Parameter name="Offset" type="double" value="-0.05"/>
        <Parameter name="Stiffness" type="double" value="5000"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.002"/>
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
