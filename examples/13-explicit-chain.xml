<!-- The hanging chain of example 01, stepped explicitly: Velocity Verlet takes no Newton solve,
     one force evaluation a step, but its Time Step must stay below the stability limit, which
     Hooke estimates from the initial state, refuses a larger step with, and writes into
     summary.json ("stability_limit"; 0.002 s here, half of example 01's step). Same simulated
     time as 01 (1 s). Compare the two runs' summaries: which one is cheaper depends on the
     scene and on the accuracy wanted (docs/accuracy.md).
       hooke examples/13-explicit-chain.xml
     Effects: Gravity, Pinned Nodes. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <ParameterList name="Generator">
      <Parameter name="Type" type="string" value="Chain"/>
      <Parameter name="Nodes X" type="int" value="40"/>
      <Parameter name="Spacing" type="double" value="0.05"/>
      <Parameter name="Stiffness" type="double" value="5000"/>
    </ParameterList>
    <Parameter name="Node Mass" type="double" value="0.02"/>
    <ParameterList name="Effects">
      <ParameterList name="Gravity"/>
      <ParameterList name="Pinned Nodes">
        <Parameter name="Nodes" type="Array(int)" value="{0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Method" type="string" value="Velocity Verlet"/>
    <Parameter name="Time Step" type="double" value="0.00125"/>
    <Parameter name="Number of Steps" type="int" value="800"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="32"/>
  </ParameterList>
</ParameterList>
