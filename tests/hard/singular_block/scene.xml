<!-- Root case 'singular_block' (tests/hard/README.md), written by hand from an adversarial
     test: nodes 0 and 1 are joined by a spring of stiffness 4 and rest length 2 at length 1, so
     the transverse part of their 3x3 diagonal blocks of J, m + h^2 T/R = 2^-6 - 4 2^-8, is
     exactly 0: the block Gauss-Seidel preconditioner cannot invert it, on the rank that owns
     them only (the other rank waited for it forever). A chain of 10 nodes beside them. -->
<ParameterList name="Hooke">
  <ParameterList name="Scene">
    <Parameter name="Vertex File" type="string" value="net.vertex"/>
    <Parameter name="Spring File" type="string" value="net.spring"/>
    <Parameter name="Node Mass" type="double" value="0.015625"/>
  </ParameterList>
  <ParameterList name="Time Integration">
    <Parameter name="Time Step" type="double" value="0.0625"/>
    <Parameter name="Number of Steps" type="int" value="2"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Progress Every" type="int" value="-1"/>
  </ParameterList>
</ParameterList>
