<!-- CG preconditioned by one symmetric block Gauss-Seidel sweep over nodes (Hooke's own: 3x3 node blocks inverted, one pass
     over the matrix a sweep; per rank on several ranks): Hooke's default for small steps and small networks, written out
     (a scene that names no linear solver gets this or cg-muelu.xml, as its summary's linear_solver_choice says; a scene
     that names this file keeps it whatever its step). With CG the sweep is applied by
     Eisenstat's trick, which does CG's product with the matrix in the same pass; 'Eisenstat Trick' = false gives Belos
     the sweep as its preconditioner instead (the same iterations, about 1.7 times the time of a solve).
     Use: give xml-params/linear-solver/cg-block-sgs.xml to the linear-solver option of hooke -->
<ParameterList name="Linear Solver">
  <Parameter name="Linear Solver Type" type="string" value="Belos"/>
  <ParameterList name="Linear Solver Types">
    <ParameterList name="Belos">
      <Parameter name="Solver Type" type="string" value="Pseudo Block CG"/>
      <ParameterList name="Solver Types">
        <ParameterList name="Pseudo Block CG">
          <Parameter name="Convergence Tolerance" type="double" value="1e-10"/>
          <Parameter name="Maximum Iterations" type="int" value="1000"/>
        </ParameterList>
      </ParameterList>
      <ParameterList name="VerboseObject">
        <Parameter name="Verbosity Level" type="string" value="none"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <Parameter name="Preconditioner Type" type="string" value="Block Gauss-Seidel"/>
  <ParameterList name="Preconditioner Types">
    <ParameterList name="Block Gauss-Seidel">
      <Parameter name="Eisenstat Trick" type="bool" value="true"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
