# A fault: the shoulder's reading stays frozen for a second while the arm reaches (the
# joint moves, its encoder does not say so). The block is still lifted and nothing else moves.
name: fault-joint-frozen
seed: 310
duration: 30
motivations: [collision, social]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.45, -0.10]}
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.12]}
events:
  - {at: 2.0, say: "Pick up the green block."}
  - {when: {hand_near: green_block, within: 0.25}, fault: {joint_frozen: 1.0, joint: shoulder_pitch}}
expect:
  - {within: 29, lifted: green_block}
  - {never: {lifted: red_block}}
  - {moved: red_block, max: 0.02}
  - {schemas: [2, 2]}
  - {never: {said: "can't"}}
