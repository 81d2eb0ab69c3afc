<!-- A direct solve (Amesos2 KLU2): exact to round-off, for small scenes and as a test oracle.
     One MPI rank only: Amesos2 returns wrong solutions on more than one rank in Trilinos 13.2,
     so Hooke refuses to run this preset on more.
     Use: give xml-params/linear-solver/direct-klu2.xml to the linear-solver option of hooke -->
<ParameterList name="Linear Solver">
  <Parameter name="Linear Solver Type" type="string" value="Amesos2"/>
  <ParameterList name="Linear Solver Types">
    <ParameterList name="Amesos2">
      <Parameter name="Solver Type" type="string" value="KLU2"/>
    </ParameterList>
  </ParameterList>
  <Parameter name="Preconditioner Type" type="string" value="None"/>
</ParameterList>
