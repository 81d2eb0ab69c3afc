<!-- CG preconditioned by MueLu smoothed aggregation (3 dofs a node, Chebyshev smoother, a direct coarse solve): fewer CG
     iterations than cg-muelu-unsmoothed.xml (the list Hooke's default takes for large steps on large networks), at about
     twice its peak memory (1219 against 640 MiB a rank on the peers' 50^3 lattice). Amesos2 is wrong on a matrix spread over more than one rank in Trilinos 13.2: on several ranks Hooke puts every level but the finest on one rank, where KLU2 is right (a relaxation there left the near rigid motions of a large time step to CG: twice the CG iterations), and relaxes the only level of a network within 'coarse: max size'.
     Hooke keeps the hierarchy across Newton iterations and time steps, and builds it anew only when CG's iterations per decade of residual reduction pass twice those of its first solve, or CG fails with it (summary.json's totals: preconditioner_builds).
     Use: give xml-params/linear-solver/cg-muelu.xml to the linear-solver option of hooke -->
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
  <Parameter name="Preconditioner Type" type="string" value="MueLu"/>
  <ParameterList name="Preconditioner Types">
    <ParameterList name="MueLu">
      <Parameter name="verbosity" type="string" value="none"/>
      <Parameter name="number of equations" type="int" value="3"/>
      <Parameter name="multigrid algorithm" type="string" value="sa"/>
      <Parameter name="smoother: type" type="string" value="CHEBYSHEV"/>
      <Parameter name="max levels" type="int" value="4"/>
      <Parameter name="coarse: max size" type="int" value="500"/>
      <Parameter name="coarse: type" type="string" value="KLU2"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
