<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator"><Parameter name="Type" type="string" value="Cloth"/></ParameterList>
    <Parameter name="Node Mass" type="double" value="0.01"/>
    <Parameter name="Mesh Density" type="double" value="5"/>
  </ParameterList>
</ParameterList>
