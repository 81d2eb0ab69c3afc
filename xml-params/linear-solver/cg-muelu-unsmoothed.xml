<!-- CG preconditioned by MueLu plain (unsmoothed) aggregation (3 dofs a node, the rigid-body modes as its
     near-null space, Chebyshev smoother, a direct coarse solve): what Hooke's default takes for large steps on large
     networks (src/solvers/linear_solver.cpp holds this list too, and a test keeps the two the same).
     Why not smoothed aggregation (cg-muelu.xml): its smoothed prolongator makes every coarse matrix denser, and Tpetra
     13.2's serial product A P, which sizes its result from an estimate before it counts it, held 567 MB at once on
     the peers' 50^3 lattice: peak memory 1219 MiB a rank against 640 here (PETSc GAMG: 703). CG takes 1.2-1.8 times
     the iterations (on 50^3 at 1000x the explicit step: 299 against 171), each cheaper; the time a step was 0.65-1.25
     of smoothed aggregation's on the 30^3 and 50^3 lattices at 100x and 1000x, 1 and 2 ranks.
     Amesos2 is wrong on a matrix spread over more than one rank in Trilinos 13.2: on several ranks Hooke puts every level but the finest on one rank, where KLU2 is right, and relaxes the only level of a network within 'coarse: max size'.
     Hooke keeps the hierarchy across Newton iterations and time steps, and builds it anew only when CG's iterations per decade of residual reduction pass twice those of its first solve, or CG fails with it (summary.json's totals: preconditioner_builds).
     Use: give xml-params/linear-solver/cg-muelu-unsmoothed.xml to the linear-solver option of hooke -->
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
      <Parameter name="multigrid algorithm" type="string" value="unsmoothed"/>
      <Parameter name="smoother: type" type="string" value="CHEBYSHEV"/>
      <Parameter name="max levels" type="int" value="4"/>
      <Parameter name="coarse: max size" type="int" value="500"/>
      <Parameter name="coarse: type" type="string" value="KLU2"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
