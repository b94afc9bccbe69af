# Thesis Interaction 4 (§1.1): as the hand comes down on a red block, the block is pushed into
# its path. A fingertip hits the block's top: the collision reaction takes the hand up, the
# block's touch tracker claims the contact point as the block's location, and the robot grasps
# and lifts the block where it now is.
name: interaction4-collision-claim
seed: 4
duration: 30
motivations: [collision, curiosity]
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.1, at: [0.45, 0.10]}
events:
  - {when: {hand_near: red_block, within: 0.11}, push: {id: red_block, velocity: [0.75, 0, 0]}}
expect:
  - {moved: red_block, min: 0.03}
  - {lifted: red_block}
  - {touched: [red_block]}
  - {belief: red_block, field: color, value: red}
  - {belief: red_block, field: weight, value: light}
  - {schemas: [1, 1]}
