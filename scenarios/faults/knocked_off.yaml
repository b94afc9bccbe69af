# A fault: the green block the robot was told to pick up is knocked off the table as the
# hand comes near. The grasps close on nothing, the request ends with a spoken reason rather than
# trying for ever, the hand goes home, and the robot forgets the block: one schema, the red block's.
name: fault-knocked-off
seed: 303
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.55, -0.10]}
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.45, 0.15]}
events:
  - {at: 2.0, say: "Pick up the green block."}
  - {when: {hand_near: green_block, within: 0.25}, push: {id: green_block, velocity: [2.5, -0.5, 0.3]}}
expect:
  - {never: {lifted: green_block}}
  - {within: 30, said: "^I can't do that"}
  - {moved: red_block, max: 0.02}
  - {schemas: [1, 1]}
