<!-- A cloth cut from a triangle mesh (cloth.obj, Wavefront OBJ as Blender or any modeller
     writes it), held along one edge (a group of the mesh), falling under gravity: the triangles'
     sides are its springs, its nodes' masses their share of the triangles' area times the
     areal density.
       hooke examples/11-mesh-cloth/scene.xml
     Effects: Gravity, Pinned Nodes, Dashpots. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Mesh File" type="string" value="cloth.obj"/>
    <!-- 0.2 kg per square metre: 128 g for the 0.8 m square -->
    <Parameter name="Mesh Density" type="double" value="0.2"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="500"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <!-- the edge y = 0, a group of the OBJ file (g clamped); a Box of positions,
             {-1, -0.001, -1, 1, 0.001, 1}, would pick the same nodes -->
        <Parameter name="Mesh Groups" type="Array(string)" value="{clamped}"/>
      </ParameterList>
      <ParameterList name="Dashpots">
        <Parameter name="Damping" type="double" value="0.01"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.0025"/>
    <Parameter name="Number of Steps" type="int" value="200"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="20"/>
  </ParameterList>
</ParameterList>
