# The bad-input suite: each case a scene (and data file) here, run on 2 ranks; each must exit
# with code 1, name the file and line (or key) and the offending value, and leave no output.
# Some inputs are accepted on purpose (docs/reliability.md): an empty spring file (free
# particles), 2-D lines mixed into a vertex file (z = 0), and, by IBAMR's rules with a warning,
# a repeated spring (the first kept), a spring from a node to itself (no force) and lines after
# the announced records (ignored).
set(d ${CMAKE_CURRENT_SOURCE_DIR})
macro(bad name)
  hooke_expect_error(bad-input.${name} EXIT 1 RANKS 2 ARGS ${d}/${name}.xml ${ARGN})
endmacro()

bad(malformed CONTAINS "malformed.xml:4:" "not well-formed")
bad(unknown-key CONTAINS "unknown-key.xml:7:" "'Output/VTK Evry'" "'VTK Every'")
bad(wrong-type CONTAINS "wrong-type.xml:7:" "'Time Integration/Number of Steps' must be an integer" "'3.5'")
bad(missing-file CONTAINS "nowhere.vertex" "cannot open")
bad(short-vertex CONTAINS "short.vertex:100:" "expected 100 vertices" "after 99")
bad(token-vertex CONTAINS "token.vertex:3:" "not a number" "'abc'")
bad(nan-vertex CONTAINS "nan.vertex:3:" "not finite" "'nan'")
bad(inf-vertex CONTAINS "inf.vertex:3:" "not finite" "'inf'")
bad(range-spring CONTAINS "range.spring:3:" "node index 3 is out of range" "'3'")
bad(negative-spring CONTAINS "negative.spring:3:" "out of range" "'-1'")
bad(stiffness-spring CONTAINS "stiffness.spring:2:" "stiffness is negative" "'-10'")
bad(rest-spring CONTAINS "rest.spring:3:" "rest length is negative" "'-0.5'")
bad(zero-mass CONTAINS "zero.mass:3:" "not positive" "'0'")
bad(negative-mass CONTAINS "negative.mass:4:" "not positive" "'-2'")
bad(count-mass CONTAINS "count.mass:1:" "2 masses but the scene has 3 nodes")
bad(mass-zero CONTAINS "mass-zero.xml:5:" "'Scene/Node Mass' must be positive" "'0'")
bad(dt-zero CONTAINS "dt-zero.xml:7:" "'Time Integration/Time Step' must be positive" "'0'")
bad(dt-nan CONTAINS "dt-nan.xml:7:" "'Time Integration/Time Step'" "'nan'")
# Teuchos alone would read these as 0.005, 1 and (0, 0, 0) or the largest double, silently.
bad(number-suffix CONTAINS "number-suffix.xml:7:" "'Time Integration/Time Step' is not a number" "'0.005abc'")
bad(steps-exponent CONTAINS "steps-exponent.xml:7:" "'Time Integration/Number of Steps' is not an integer" "'1e3'")
bad(array-token CONTAINS "array-token.xml:7:" "'Scene/Effects/Gravity/Acceleration': element 1 is not a number" "'g'")
bad(array-overflow CONTAINS "array-overflow.xml:7:" "element 2 must be a finite number" "'-1e999'")
bad(steps-negative CONTAINS "steps-negative.xml:7:" "'Time Integration/Number of Steps' must be at least 0" "'-4'")
bad(pin-range CONTAINS "pin-range.xml" "Pinned Nodes/Nodes" "node 5 is out of range")
bad(load-missing-node CONTAINS "loads.txt:2:" "node index 7 is out of range" "'7'")
bad(planar-lattice CONTAINS "planar-lattice.xml" "Scene/Generator builds 4 of 8 nodes off the plane")
# std::stod refuses a subnormal; the validator then says what is wrong with it.
bad(set-subnormal --set "Time Integration/Time Step=1e-310"
  CONTAINS "'Time Integration/Time Step' must be positive")
# Several structures: IBAMR's index offsets, each structure's keys in its own sublist.
bad(structures-scene-key CONTAINS "structures-scene-key.xml:4:" "'Scene/Spring File' is a structure's key")
bad(structures-unknown-key CONTAINS "structures-unknown-key.xml:6:" "'Scene/Structures/a/Sprig File'" "'Spring File'")
bad(structures-unnamed-effect CONTAINS "structures-unnamed-effect.xml:10:" "'Scene/Structures/b/Beam File' is read by Scene/Effects/Beams")
bad(structures-slash CONTAINS "structures-slash.xml:3:" "a structure's name may not hold '/'")
bad(structures-empty CONTAINS "none.vertex:1:" "structure 'b' lists no nodes")
bad(xspring-range CONTAINS "range.xspring:3:" "node index 6 is out of range" "0, 6)" "'6'")
# The same checks on YAML scenes, and what YAML adds: tabs, indentation, one top-level key.
macro(bad_yaml name)
  hooke_expect_error(bad-input.${name} EXIT 1 RANKS 2 ARGS ${d}/${name}.yaml ${ARGN})
endmacro()
bad_yaml(yaml-indent CONTAINS "yaml-indent.yaml:6:" "'Dimension' is indented by 3 spaces" "'Scene' (line 4) by 4")
bad_yaml(yaml-tab CONTAINS "yaml-tab.yaml:3:" "a tab in the indentation")
bad_yaml(yaml-twice CONTAINS "yaml-twice.yaml:4:" "'Scene/Node Mass' is given twice (first on line 3)")
bad_yaml(yaml-unknown-key CONTAINS "yaml-unknown-key.yaml:3:" "unknown key 'Output/VTK Evry'" "'VTK Every'")
bad_yaml(yaml-number-suffix CONTAINS "yaml-number-suffix.yaml:3:" "'Time Integration/Time Step' must be a number, not text" "'0.005abc'")
bad_yaml(yaml-wrong-type CONTAINS "yaml-wrong-type.yaml:3:" "'Time Integration/Number of Steps' must be an integer" "'3.5'")
bad_yaml(yaml-mass-zero CONTAINS "yaml-mass-zero.yaml:3:" "'Scene/Node Mass' must be positive" "'0'")
bad_yaml(yaml-array-overflow CONTAINS "yaml-array-overflow.yaml:5:" "'Scene/Effects/Gravity/Acceleration': element 2 must be a finite number" "'-1e999'")
bad_yaml(yaml-malformed CONTAINS "yaml-malformed.yaml:5:" "not a valid Teuchos YAML parameter list")
bad_yaml(yaml-no-root CONTAINS "yaml-no-root.yaml:1:" "the top-level key 'Scene' is taken as the name of the whole list")
bad_yaml(yaml-two-roots CONTAINS "yaml-two-roots.yaml:4:" "a second top-level key 'Time Integration'")
bad_yaml(yaml-nan CONTAINS "yaml-nan.yaml:3:" "'Time Integration/Time Step' must be a number" "'.nan'")
# Meshes (Mesh File): the mesh's own lines, and the keys that go with a mesh.
bad(mesh-range CONTAINS "range.vtk:13:" "point index 5 is out of range" "0, 5)" "'5'")
bad(mesh-stiffness CONTAINS "mesh-stiffness.xml:3:" "take their stiffness from 'Scene/Uniform Spring Stiffness'")
bad(mesh-and-vertex CONTAINS "mesh-and-vertex.xml:4:" "'Scene/Vertex File' and 'Scene/Mesh File' both give the nodes")
bad(mesh-mass-file CONTAINS "mesh-mass-file.xml:6:" "'Scene/Mass File' and a Mesh Density both give masses")
# Hooke 0.1 took a generator's masses of 1 then, and Node Mass was lost (an adversarial review).
bad(density-without-mesh CONTAINS "density-without-mesh.xml:5:" "'Scene/Mesh Density'" "gives no Mesh File")
bad(pin-box CONTAINS "pin-box.xml" "Pinned Nodes/Box: give {xmin, ymin, zmin, xmax, ymax, zmax}")
bad(pin-box-empty CONTAINS "pin-box-empty.xml" "Pinned Nodes/Box: no node lies in the box")
bad(mesh-group CONTAINS "mesh-group.xml" "Pinned Nodes/Mesh Groups: the mesh has no group 'edge'; it has 'sheet'")
# What Teuchos's YAML reader would misread without a word, refused with its line.
bad_yaml(yaml-array-bool CONTAINS "yaml-array-bool.yaml:5:" "an array of numbers and true or false" "'[0, 0, true]'")
bad_yaml(yaml-flow-bool CONTAINS "yaml-flow-bool.yaml:4:" "would read true as 0" "'[5, true]'")
bad_yaml(yaml-hash-value CONTAINS "yaml-hash-value.yaml:3:" "would be read as 'run'" "'run#1.txt'")
bad_yaml(yaml-escape CONTAINS "yaml-escape.yaml:3:" "'Output/Positions File' holds an escape")
bad_yaml(yaml-block-indent CONTAINS "yaml-block-indent.yaml:5:" "indented less than the text above it (from line 4)")
bad_yaml(yaml-folded CONTAINS "yaml-folded.yaml:3:" "a folded text")
bad_yaml(yaml-dash-list CONTAINS "yaml-dash-list.yaml:6:" "write an array on its key's line")
bad_yaml(yaml-empty-array CONTAINS "yaml-empty-array.yaml:5:" "an empty array" "leave the key out")
bad_yaml(yaml-root-value CONTAINS "yaml-root-value.yaml:1:" "the top-level key 'Hooke' holds the lists" "'5'")
bad_yaml(yaml-hash-key CONTAINS "yaml-hash-key.yaml:4:" "expected 'key: value'" "'Pinned Nodes #x:'")
bad(long-value CONTAINS "long-value.xml:3:" "'Output/VTK Name' is 30000 characters long")
# A --linear-solver file's errors name it.
hooke_expect_error(bad-input.prec-type EXIT 1 RANKS 2 ARGS ${d}/good.xml --linear-solver ${d}/prec-type.yaml
  CONTAINS "prec-type.yaml: Linear Solver/Preconditioner Types/Ifpack2/Prec Type: 'RELAXATIONX' is not an Ifpack2 preconditioner")
# A value the command line gave is named as given there, not at the file's line for the key.
hooke_expect_error(bad-input.set-range EXIT 1 RANKS 2
  ARGS ${d}/good.xml --set "Time Integration/Time Step=-1"
  CONTAINS "good.xml: --set 'Time Integration/Time Step=-1': 'Time Integration/Time Step' must be positive")
hooke_expect_error(bad-input.set-unknown-key EXIT 1 RANKS 2 ARGS ${d}/good.xml --set "Output/VTK Evry=3"
  CONTAINS "--set 'Output/VTK Evry=3': unknown key 'Output/VTK Evry'")
bad(springs-without-nodes CONTAINS "none.vertex:1:" "lists no nodes: there is nothing to simulate")
hooke_expect_error(bad-input.unwritable-output EXIT 1 RANKS 2 KEEP_OUTPUT_DIR
  ARGS ${d}/good.xml --output-dir ${d}/good.vertex/out
  CONTAINS "Output/Directory" "good.vertex/out")

# Accepted inputs: each must run to the end, and say what it made of the input.
foreach(name empty-spring mixed-vertex duplicate-spring self-spring long-vertex zero-spring
             zero-beam)
  add_test(NAME bad-input.accepted.${name}
    COMMAND ${HOOKE_MPIEXEC} 2 $<TARGET_FILE:hooke_app> ${d}/${name}.xml
      --output-dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(bad-input.accepted.${name} PROPERTIES LABELS cli PROCESSORS 2
    ENVIRONMENT "${HOOKE_TEST_ENV}" PASS_REGULAR_EXPRESSION "hooke: 10 steps of 3 nodes")
endforeach()
set_tests_properties(bad-input.accepted.duplicate-spring PROPERTIES PASS_REGULAR_EXPRESSION
  "duplicate.spring:4: spring 2 joins nodes 1 and 0 again \\\\(first on line 2\\\\); skipped.*hooke: 10 steps of 3 nodes")
set_tests_properties(bad-input.accepted.self-spring PROPERTIES PASS_REGULAR_EXPRESSION
  "self.spring:3: spring 1 joins node 2 to itself; it exerts no force.*hooke: 10 steps of 3 nodes")
set_tests_properties(bad-input.accepted.zero-spring PROPERTIES PASS_REGULAR_EXPRESSION
  "zero.spring: 1 of 2 springs has zero stiffness and exerts no force \\(IBAMR warns of it too\\); Scene/Uniform Spring Stiffness gives them one.*hooke: 10 steps of 3 nodes")
set_tests_properties(bad-input.accepted.zero-beam PROPERTIES PASS_REGULAR_EXPRESSION
  "zero.beam: 1 of 1 beams has zero rigidity and exerts no force \\(IBAMR warns of it too\\); Uniform Rigidity gives them one.*hooke: 10 steps of 3 nodes")
set_tests_properties(bad-input.accepted.long-vertex PROPERTIES PASS_REGULAR_EXPRESSION
  "long.vertex:5: 1 data line after the 3 vertices the first line announces, ignored.*hooke: 10 steps of 3 nodes")
hooke_label_tests()
