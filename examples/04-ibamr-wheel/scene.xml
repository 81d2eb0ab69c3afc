<!-- An IBAMR-format structure run unchanged: wheel.vertex, wheel.spring, wheel.target and
     wheel.anchor as IBAMR writes them, plus two point loads that twist the wheel out of its
     plane.
       hooke examples/04-ibamr-wheel/scene.xml
     Effects: Target Points, Pinned Nodes (the hub), Point Loads (ramped in over 0.2 s). -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="wheel.vertex"/>
    <Parameter name="Spring File" type="string" value="wheel.spring"/>
    <Parameter name="Node Mass" type="double" value="0.01"/>
    <ParameterList name="Effects">
      <ParameterList name="Target Points">
        <Parameter name="File" type="string" value="wheel.target"/>
      </ParameterList>
      <ParameterList name="Pinned Nodes">
        <Parameter name="File" type="string" value="wheel.anchor"/>
      </ParameterList>
      <ParameterList name="Point Loads">
        <Parameter name="File" type="string" value="wheel.loads"/>
        <Parameter name="Ramp Time" type="double" value="0.2"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.005"/>
    <Parameter name="Number of Steps" type="int" value="200"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="10"/>
  </ParameterList>
</ParameterList>
