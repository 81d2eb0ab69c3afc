<!-- CG preconditioned by incomplete Cholesky/LU with level-0 fill (Ifpack2 RILUK, per rank): fewest iterations, costly set-up (rebuilt every Newton iteration in Trilinos 13.2).
     Use: give xml-params/linear-solver/cg-riluk.xml to the linear-solver option of hooke -->
<ParameterList name="Linear Solver">
  <Parameter name="Linear Solver Type" type="string" value="Belos"/>
  <ParameterList name="Linear Solver Types">
    <ParameterList name="Belos">
      <Parameter name="Solver Type" type="string" value="Pseudo Block CG"/>
      <ParameterList name="Solver Types">
        <ParameterList name="Pseudo Block CG">
          <Parameter name="Convergence Tolerance" type="double" value="1e-10"/>
          <Parameter name="Maximum Iterations" type="int" value="2000"/>
        </ParameterList>
      </ParameterList>
      <ParameterList name="VerboseObject">
        <Parameter name="Verbosity Level" type="string" value="none"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <Parameter name="Preconditioner Type" type="string" value="Ifpack2"/>
  <ParameterList name="Preconditioner Types">
    <ParameterList name="Ifpack2">
      <Parameter name="Prec Type" type="string" value="RILUK"/>
      <ParameterList name="Ifpack2 Settings">
        <Parameter name="fact: iluk level-of-fill" type="int" value="0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
