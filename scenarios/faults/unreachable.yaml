# A fault: the red block is asked for where the arm cannot reach it (the table's far
# corner). The plan fails and the robot says so rather than trying for ever; nothing else moves.
name: fault-unreachable
seed: 305
duration: 20
motivations: [collision, social]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.82, 0.30]}
    - {id: blue_block, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.45, 0.0]}
events:
  - {at: 2.0, say: "Pick up the red block."}
expect:
  - {never: {lifted: red_block}}
  - {within: 19, said: "^I can't do that"}
  - {moved: blue_block, max: 0.02}
