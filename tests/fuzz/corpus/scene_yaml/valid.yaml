%YAML 1.1
---
Hooke:
  # The network: nodes, links, masses, velocities
  Scene:
    # IBAMR .vertex file (first line N, then x y z a line), relative to the scene file's folder;
    # give this, a Generator sublist or Structures
    Vertex File: ''
    # IBAMR .spring file (first line M, then i j stiffness rest_length a line), relative to the
    # scene file's folder; omit for free particles
    Spring File: ''
    # IBAMR .xspring file, as a .spring file but numbering the nodes of all structures (each
    # structure's after the previous one's), as IBAMR's cross springs do
    Cross Spring File: ''
    # A mesh (legacy VTK .vtk or Gmsh .msh, ASCII, or Wavefront .obj), relative to the scene file's
    # folder, in place of Vertex and Spring Files: its points are the nodes and each edge of its
    # cells one spring, of rest length the edge's length and stiffness Uniform Spring Stiffness
    # (required)
    Mesh File: ''
    # When > 0, the mesh's nodes get lumped masses: Mesh Density times each node's share of the
    # length, area or volume of the mesh's lines, polygons or tetrahedra (those of the highest
    # dimension; the mesh after Length Scale Factor); 0: Node Mass
    Mesh Density: 0.0
    # IBAMR .mass file (first line M, then 'i mass kappa' a line): node i carries a massive point
    # (IBAMR's PenaltyIBMethod), a node of that mass tied to it by a zero-rest-length spring of
    # stiffness kappa; massive points are appended after all structures' nodes, their springs after
    # all other springs
    Massive Points File: ''
    # IBAMR's uniform_spring_stiffness: when >= 0, the stiffness of every spring of the Spring File
    # (and of the Mesh File, which needs it); negative: each spring's own
    Uniform Spring Stiffness: -1.0
    # IBAMR's uniform_spring_rest_length: when >= 0, the rest length of every spring of the Spring
    # File (not scaled by Length Scale Factor); negative: each spring's own
    Uniform Spring Rest Length: -1.0
    # IBAMR's uniform_bdry_mass: when >= 0, every node's massive point has this mass (0: none),
    # Massive Points File or not; negative: the file's
    Uniform Boundary Mass: -1.0
    # IBAMR's uniform_bdry_mass_stiffness: when >= 0, the stiffness of every massive point's spring;
    # negative: the file's
    Uniform Boundary Mass Stiffness: -1.0
    # Hooke's own mass file (first line N, then one mass a line; not IBAMR's .mass, which lists i
    # mass kappa); replaces Node Mass when given
    Mass File: ''
    # Initial velocities (count line, then vx vy vz a line); default: at rest
    Velocity File: ''
    # Mass of every node (> 0) when no Mass File is given
    Node Mass: 1.0
    # 3, or 2 for a planar run, as IBAMR's 2-D runs: a third vertex column is ignored (z = 0) and
    # every node's z is held at 0
    Dimension: 3
    # IBAMR's length_scale_factor (> 0): vertex positions and spring rest lengths are multiplied by
    # it
    Length Scale Factor: 1.0
    # IBAMR's posn_shift: added to every vertex position before the scaling (IBAMR: X = Length Scale
    # Factor (X + Position Shift)), three components
    Position Shift: [0.0, 0.0, 0.0]
    # Several structures, as IBAMR's structure_names lists them: one sublist each, in order, named
    # as the scene likes, each with its own files (structure files number its own nodes, which
    # follow the previous structure's). Scene's own Vertex, Spring, Cross Spring and Massive Points
    # Files and Uniform keys are then not given
    Structures:
      # One structure, under a name of the scene's choosing, with its own files
      (structure name):
        # IBAMR .vertex file (first line N, then x y z a line), relative to the scene file's folder
        # (required)
        Vertex File: ''
        # IBAMR .spring file (first line M, then i j stiffness rest_length a line), relative to the
        # scene file's folder; omit for free particles
        Spring File: ''
        # IBAMR .xspring file, as a .spring file but numbering the nodes of all structures (each
        # structure's after the previous one's), as IBAMR's cross springs do
        Cross Spring File: ''
        # A mesh (legacy VTK .vtk or Gmsh .msh, ASCII, or Wavefront .obj), relative to the scene
        # file's folder, in place of Vertex and Spring Files: its points are the nodes and each edge
        # of its cells one spring, of rest length the edge's length and stiffness Uniform Spring
        # Stiffness (required)
        Mesh File: ''
        # When > 0, the mesh's nodes get lumped masses: Mesh Density times each node's share of the
        # length, area or volume of the mesh's lines, polygons or tetrahedra (those of the highest
        # dimension; the mesh after Length Scale Factor); 0: Node Mass
        Mesh Density: 0.0
        # IBAMR .mass file (first line M, then 'i mass kappa' a line): node i carries a massive
        # point (IBAMR's PenaltyIBMethod), a node of that mass tied to it by a zero-rest-length
        # spring of stiffness kappa; massive points are appended after all structures' nodes, their
        # springs after all other springs
        Massive Points File: ''
        # IBAMR .beam file of this structure, numbering its nodes; read by Scene/Effects/Beams,
        # which the scene must name
        Beam File: ''
        # IBAMR .target file of this structure, numbering its nodes; read by Scene/Effects/Target
        # Points, which the scene must name
        Target File: ''
        # IBAMR .anchor file of this structure, numbering its nodes; read by Scene/Effects/Pinned
        # Nodes, which the scene must name
        Anchor File: ''
        # IBAMR's uniform_spring_stiffness: when >= 0, the stiffness of every spring of the Spring
        # File (and of the Mesh File, which needs it); negative: each spring's own
        Uniform Spring Stiffness: -1.0
        # IBAMR's uniform_spring_rest_length: when >= 0, the rest length of every spring of the
        # Spring File (not scaled by Length Scale Factor); negative: each spring's own
        Uniform Spring Rest Length: -1.0
        # IBAMR's uniform_bdry_mass: when >= 0, every node's massive point has this mass (0: none),
        # Massive Points File or not; negative: the file's
        Uniform Boundary Mass: -1.0
        # IBAMR's uniform_bdry_mass_stiffness: when >= 0, the stiffness of every massive point's
        # spring; negative: the file's
        Uniform Boundary Mass Stiffness: -1.0
    # The effects the scene simulates, one sublist each; an effect not named here is never built.
    # Springs exist whenever there are links
    Effects:
      # Hookean links (Peskin's note): the links of Spring File or the Generator; they exist
      # whenever the network has links, and need no sublist
      Springs: {}
      # A uniform acceleration on every node: F = M g
      Gravity:
        # g, three components
        Acceleration: [0.0, 0.0, -9.81]
      # Nodes held exactly at their initial positions (not a penalty)
      Pinned Nodes:
        # 0-based indices of the pinned nodes
        # Nodes: []  (empty; leave the key out)
        # {xmin, ymin, zmin, xmax, ymax, zmax}: pins every node whose initial position lies in this
        # box (its faces included), as a mesh's boundary is picked; adds to Nodes and File
        # Box: []  (empty; leave the key out)
        # Names of parts of the scene's mesh (Mesh File: Gmsh's physical groups, OBJ's g groups;
        # with Structures '<structure>/<group>'): pins every node of each; adds to Nodes and File
        # Mesh Groups: []  (empty; leave the key out)
        # IBAMR .anchor file (first line M, then one node index a line), relative to the scene's
        # folder, numbering the nodes of all structures; adds to Nodes and to the structures' Anchor
        # Files
        File: ''
      # Constant external forces on listed nodes, optionally ramped
      Point Loads:
        # Loads: first line M, then M lines 'i fx fy fz', relative to the scene's folder (required)
        File: ''
        # Scale the loads by min(t / Ramp Time, 1), t the time at the end of the step; 0: full loads
        # from the start
        Ramp Time: 0.0
      # Linear dampers along every link: F_k = D ((U_j - U_k) . e) e
      Dashpots:
        # D of every link, unless a File gives one per link
        Damping: 0.0
        # Per-link damping: first line M (the number of links), then one D a line, relative to the
        # scene's folder
        File: ''
        # Symmetrized: (G + G^T)/2, CG stays valid and Newton converges linearly to the exact root;
        # Exact: G, quadratic, needs GMRES
        Tangent: Symmetrized
      # Nodes tied to target positions by zero-rest-length springs
      Target Points:
        # IBAMR .target file (first line M, then 'i kappa [eta]' a line), relative to the scene's
        # folder, numbering the nodes of all structures (required unless a structure gives its
        # Target File, or Uniform Stiffness or Uniform Damping is given)
        File: ''
        # Targets in .vertex format, one per line of File in the same order, taken as written (not
        # scaled or shifted by Length Scale Factor and Position Shift); default: each node's initial
        # position
        Target Positions File: ''
        # IBAMR's uniform_target_stiffness: when >= 0, every node of the structure is a target point
        # at its initial position with this kappa (File then optional, giving eta); negative: the
        # File's targets
        Uniform Stiffness: -1.0
        # IBAMR's uniform_target_damping: when >= 0, every node of the structure is a target point
        # with this eta (File then optional, giving kappa); negative: the File's
        Uniform Damping: -1.0
      # A rigid half-space n . x >= c, as a one-sided penalty
      Ground:
        # n, pointing out of the ground (normalised by Hooke)
        Normal: [0.0, 0.0, 1.0]
        # c: the ground is n . x < c
        Offset: 0.0
        # k: penalty force per unit penetration (> 0)
        Stiffness: 10000.0
      # IBAMR's three-point bending: energy c/2 |X_prev - 2 X_curr + X_next - curvature|^2 for each
      # beam of an IBAMR .beam file
      Beams:
        # IBAMR .beam file (first line M, then 'prev curr next rigidity [cx cy [cz]]' a line),
        # relative to the scene's folder, numbering the nodes of all structures; required unless a
        # structure gives its Beam File
        File: ''
        # IBAMR's uniform_beam_bend_rigidity: when >= 0, the rigidity of every beam (mesh-dependent:
        # EI / ds^3); negative: each beam's own
        Uniform Rigidity: -1.0
    # A built-in network instead of Vertex and Spring files
    Generator:
      # Which network to build.
      Type: Lattice
      # Nodes along x (Chain, Cloth, Lattice).
      Nodes X: 10
      # Nodes along y (Cloth, Lattice).
      Nodes Y: 10
      # Nodes along z (Lattice).
      Nodes Z: 10
      # Nodes of a Random Network.
      Number of Nodes: 500
      # Grid spacing, > 0. A Random Network fills a cube of side Spacing * cbrt(Number of Nodes), so
      # its nodes are about Spacing apart.
      Spacing: 1.0
      # Stiffness of the axis-aligned links, and of all Random Network links unless Maximum
      # Stiffness > 0.
      Stiffness: 100.0
      # Stiffness of the diagonals of every Cloth square and every Lattice cube face; 0 means no
      # diagonal links.
      Diagonal Stiffness: 0.0
      # If > 0, each Random Network link's stiffness is log-uniform in [Stiffness, Maximum
      # Stiffness].
      Maximum Stiffness: 0.0
      # A Random Network links each node to this many nearest other nodes.
      Neighbours: 6
      # Rest length of each link as a multiple of its initial (unjittered) length.
      Rest Length Factor: 1.0
      # Each coordinate moves by a uniform random amount in [-j, j] * Spacing after the rest lengths
      # are set, so a jittered network starts stressed.
      Position Jitter: 0.0
      # Seed of the random number generator.
      Seed: 1
  # Time stepping
  Time Integration:
    # Time integrator: Backward Euler (implicit, first order, strongly dissipative), BDF2 (implicit,
    # second order; its first step is backward Euler) or Velocity Verlet (explicit, symplectic,
    # second order, first order in velocity-dependent forces such as Dashpots; fixed steps below its
    # stability limit, which it estimates from the initial state, a Ground's stiffness included, and
    # refuses a Time Step above; a step that the network has stiffened beyond it is halved;
    # docs/accuracy.md says from which dt implicit steps pay)
    Method: Backward Euler
    # Time step dt (> 0); with Adaptive, the first step and the unit of the output times
    Time Step: 0.01
    # Steps to take (>= 0), counted from step 0, also after a restart; with Adaptive, the run ends
    # at Number of Steps * Time Step whatever steps that takes
    Number of Steps: 10
    # Simulated time at which the run ends, instead of Number of Steps (give one of the two); with
    # fixed steps a whole number of Time Steps. 0: Number of Steps * Time Step. Counted from t = 0,
    # also after a restart
    End Time: 0.0
    # A step whose Newton solve fails (after trying the other Initial Guess) is redone as two half
    # steps, recursively, at most this many times; then the run stops with an error (0: no
    # sub-stepping). Not used with Adaptive, whose controller shrinks the step instead
    Maximum Step Halvings: 6
    # Adaptive time steps with local error control; on when the scene names this sublist. Frames
    # land at multiples of VTK Every * Time Step, and the run ends at Number of Steps * Time Step
    Adaptive:
      # Largest accepted estimate of a step's local error: the largest displacement error of any
      # node, relative to the network's size (its bounding-box diagonal). Keep it well above the
      # Newton tolerances, which bound how well the estimate is known
      Tolerance: 1e-04
      # dt_new = dt * safety * (Tolerance / error)^(1 / (order + 1)); below 1 so that the next step
      # is likely accepted
      Safety Factor: 0.9
      # Largest factor by which one step may exceed the last (BDF2 stays second order up to 2.4)
      Growth Limit: 2.0
      # Smallest factor by which a step rejected for its error is cut in one go (a step whose Newton
      # solve fails, from both initial guesses, is halved)
      Shrink Limit: 0.2
      # A step that must be smaller than this to meet the tolerance stops the run with an error; 0:
      # Time Step * 1e-6
      Minimum Time Step: 0.0
      # Largest step taken; 0: no limit but the output times
      Maximum Time Step: 0.0
  # Newton's method per step
  Nonlinear Solver:
    # Newton stops when at every free node k, |r_k| <= this * (M_k |X_k - Z_k| + h^2 sum |f|): the
    # residual is this small against the terms it is the difference of (every force on k counted by
    # its size; docs/robustness.md). Node by node, so heavy, stiff or far nodes do not set the scale
    # for the others; also tested at the initial guess
    Relative Tolerance: 1e-10
    # Newton also stops when ||r|| <= this (2-norm over all dofs); 0 turns the test off
    Absolute Tolerance: 0.0
    # Newton also stops when a full Newton correction from a converged linear solve moves no node k
    # by more than this * the median link length + 16 eps |X_k| (the round-off of its coordinates):
    # where the residual cannot fall further (stiff penalties, coordinates far from the origin), the
    # root is then that near; 0 turns the test off
    Update Tolerance: 1e-12
    # Newton iterations allowed per step
    Maximum Iterations: 25
    # Iterations allowed the trust-region method (Steihaug-Toint CG on the incremental potential),
    # the last resort of a step whose Newton solves failed from both initial guesses, before a
    # halved step (docs/robustness.md); 0 turns it off. Only where every effect is conservative
    Trust-Region Iterations: 200
    # The Newton matrix: Exact (the full tangent; CG breaks down where compressed springs make it
    # indefinite), Projected (negative rotational stiffness clamped at zero: always SPD), On Demand
    # (exact, and an iteration whose Krylov solve breaks down or whose direction does not descend is
    # redone with the projected tangent). The root is the same
    Tangent: On Demand
    # Energy: backtracking (Armijo) on the step's incremental potential, on ||r|| where an effect is
    # not conservative; Watchdog: the same, but a full step that fails the test is taken anyway for
    # up to 8 iterations, until the potential falls below where that began, else back there and
    # backtrack (for very large dt, where backtracking crawls; as Energy where an effect's tangent
    # jumps, as the Ground's); Full Step: plain Newton
    Line Search: Watchdog
    # When the Krylov solve with the exact tangent fails (CG breaks down where compressed springs
    # make J indefinite), J is solved again by this before the projected tangent is tried: Direct
    # (Amesos2 KLU2, the matrix gathered on rank 0), GMRES (Belos, with the Linear Solver's
    # preconditioner), Automatic (Direct up to 20000 nodes, else GMRES), None (straight to the
    # projected tangent, as Tangent says)
    Indefinite Solver: Automatic
    # The relative residual each Newton iteration's Krylov solve is asked for: Eisenstat-Walker
    # (choice 2: 0.01 first, then (||r_k|| / ||r_k-1||)^1.618, safeguarded, at most 0.9, never below
    # the Linear Solver's tolerance; the Linear Solver's tolerance once ||r|| stalls, and for the
    # update test) or Constant (the Linear Solver's tolerance every iteration). The stopping test,
    # and so the root, is the same; direct solves are always Constant
    Forcing Term: Eisenstat-Walker
    # Step-length reductions allowed per line search
    Maximum Backtracks: 20
    # Newton's starting point: Previous Positions (X^n) or Inertial Predictor (Z = X^n + dt U^n);
    # when a step fails, the other is tried before the step is cut
    Initial Guess: Previous Positions
    # Handed to NOX as it is (see NOX's documentation): 'Nonlinear Solver', 'Direction', 'Line
    # Search', 'Printing', 'Solver Options'. Where it sets no 'Direction/Method' or 'Line
    # Search/Method', Hooke's Tangent and Line Search apply; the linear tolerance is the Belos
    # 'Convergence Tolerance' unless 'Direction/Newton/Linear Solver/Tolerance' is given
    NOX: {}
  # Which rank owns which node, and in which order each keeps its own
  Distribution:
    # Which rank owns which node: Blocks (contiguous blocks of node index, the input's order),
    # Coordinates (Zoltan2's multi-jagged cuts of the node positions), Graph (Zoltan2 with Scotch on
    # the link graph, on rank 0; the fewest cut links, but Scotch cuts differently run to run, so
    # reruns agree only to the solver tolerance), Automatic (Coordinates when its cut is under 0.8
    # of the blocks', else Blocks; one rank: Blocks)
    Partition: Automatic
    # The order in which each rank keeps its own nodes (the outputs keep the input's): None
    # (increasing node index), RCM (reverse Cuthill-McKee on the links: level by level, the order
    # Gauss-Seidel converges best in), Hilbert (along a Hilbert curve through the positions),
    # Automatic (RCM when the links join nodes over 4 times farther apart in the input's order than
    # in RCM's, in geometric mean; docs/performance.md)
    Renumber: Automatic
    # Zoltan2's largest part over the average part (Coordinates and Graph)
    Imbalance Tolerance: 1.05
  # What is written, and where
  Output:
    # Folder for every output file, relative to the working directory; created if needed
    Directory: hooke-output
    # Final positions: one node a line, x y z, 17 significant digits; empty: not written
    Positions File: positions.txt
    # Final positions of the structure's nodes (massive points left out: the scene makes them again)
    # as an IBAMR .vertex file (the count, then x y z a line), so that a run's end can start another
    # (Scene/Vertex File); empty: not written
    Final Vertex File: final.vertex
    # Final velocities, same format; empty: not written
    Velocities File: velocities.txt
    # JSON run summary: per step Newton and linear iterations, residual norms, times; empty: not
    # written
    Summary File: summary.json
    # Write a ParaView .vtu frame every this many steps (and at step 0), listed in a .pvd series; 0:
    # no VTK output
    VTK Every: 0
    # A progress line (step, simulated time, Newton and CG iterations, ETA) from rank 0 every this
    # many steps, a line each; 0: on a terminal one line updated in place every step, otherwise (a
    # pipe, a log, any run under mpirun or srun) about ten lines a run; -1: none
    Progress Every: 0
    # Base name of the .pvd series and its .vtu frames (NAME_000000.vtu...), in Output/Directory;
    # may name a subfolder (frames/run)
    VTK Name: hooke
    # Every step's record (the summary's 'steps'), one JSON object a line, appended as the run goes;
    # empty: kept in a temporary until the summary is written
    Steps File: steps.jsonl
    # Refuse to start while another hooke run writes into Output/Directory (a lock on the folder,
    # released however the run ends); false: runs may share the folder, each with output names of
    # its own
    Lock Directory: true
  # Checkpoints to continue a run from (hooke scene.xml --restart FILE)
  Checkpoint:
    # Write a checkpoint every this many steps; 0: not by step count
    Every: 0
    # Write a checkpoint when this much wall time has passed since the last; 0: not by time
    Every Seconds: 0.0
    # Write a checkpoint when the run completes, so that it can be continued past its end: --restart
    # it with more Number of Steps or a later End Time
    At End: true
    # The checkpoint, in Output/Directory; each one replaces the last, atomically. Continue with
    # hooke scene.xml --restart <it>
    File: checkpoint.hkp
  # A Stratimikos list (validated by Stratimikos, Belos and Ifpack2 themselves); default: Belos
  # Pseudo Block CG + Hooke's Block Gauss-Seidel, tolerance 1e-10
  # (xml-params/linear-solver/cg-block-sgs.xml)
  Linear Solver:
    Linear Solver Type: Belos
    Linear Solver Types:
      Belos:
        Solver Type: Pseudo Block CG
        Solver Types:
          Pseudo Block CG:
            Convergence Tolerance: 1e-10
            Maximum Iterations: 1000
        VerboseObject:
          Verbosity Level: none
    Preconditioner Type: Block Gauss-Seidel
...
