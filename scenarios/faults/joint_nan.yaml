# A fault: the elbow's reading is NaN for half a second while the arm reaches. The arm
# keeps the last good reading and fails its motion with the reason; the next motion waits for the
# reading to come back, and the block is lifted.
name: fault-joint-nan
seed: 309
duration: 30
motivations: [collision, social]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.45, -0.10]}
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.12]}
events:
  - {at: 2.0, say: "Pick up the green block."}
  - {when: {hand_near: green_block, within: 0.25}, fault: {joint_nan: 0.5, joint: elbow}}
expect:
  - {within: 29, lifted: green_block}
  - {never: {lifted: red_block}}
  - {moved: red_block, max: 0.02}
  - {schemas: [2, 2]}
  - {never: {said: "can't"}}
