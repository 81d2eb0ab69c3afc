<!-- IBAMR's ex3 filament (examples/IB/explicit/ex3 in IBAMR's repository) without its fluid:
     fila_256.vertex, .spring, .beam and .target exactly as IBAMR ships them, read by IBAMR's
     rules, with the values that ex3's input2d gives through IBAMR's structure keys:
       hooke examples/07-ibamr-filament/scene.xml
     ds = 3.84 / 256 = 0.015; the spring file holds stiffness 0 and the beam file rigidity 0,
     which IBAMR replaces by uniform values, and so does Hooke:
       * springs: ex3 registers T = 36000 (R/ds - 1), Hooke's law with stiffness 36000/ds;
       * beams: rigidity bend_rigidity * ds / ds^4 = 0.1 / ds^3 (IBAMR's mesh-dependent form);
       * massive points (PenaltyIBMethod): each node carries a mass 4e-4 * ds tied to it by a
         spring of stiffness 1e4; gravity pulls the masses, which drag the filament down.
     The filament's own nodes are massless in IBAMR (the fluid moves them); Hooke gives them a
     small mass. The target point holds node 0, so the filament swings about its top end.
     Effects: Springs, Beams, Target Points, Gravity. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <!-- ex3 is a 2-D run: the filament moves in its plane. -->
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Vertex File" type="string" value="fila_256.vertex"/>
    <Parameter name="Spring File" type="string" value="fila_256.spring"/>
    <Parameter name="Uniform Spring Stiffness" type="double" value="2.4e6"/>
    <Parameter name="Uniform Spring Rest Length" type="double" value="0.015"/>
    <Parameter name="Uniform Boundary Mass" type="double" value="6e-6"/>
    <Parameter name="Uniform Boundary Mass Stiffness" type="double" value="1e4"/>
    <Parameter name="Node Mass" type="double" value="6e-8"/>
    <ParameterList name="Effects">
      <ParameterList name="Beams">
        <Parameter name="File" type="string" value="fila_256.beam"/>
        <Parameter name="Uniform Rigidity" type="double" value="29629.62962962963"/>
      </ParameterList>
      <ParameterList name="Target Points">
        <Parameter name="File" type="string" value="fila_256.target"/>
      </ParameterList>
      <ParameterList name="Gravity">
        <Parameter name="Acceleration" type="Array(double)" value="{0.0, -980.0, 0.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="1e-4"/>
    <Parameter name="Number of Steps" type="int" value="200"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="VTK Every" type="int" value="10"/>
  </ParameterList>
</ParameterList>
