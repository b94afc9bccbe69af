# Thesis Interaction 1 (§1.1): a light green block and a heavy gray lantern battery on the table.
# Curiosity alone reaches for, lifts and puts down each one; the robot ends believing the block
# green, a block and light, and the battery gray, a block and heavy.
name: interaction1-explore
seed: 1
duration: 40
motivations: [collision, curiosity]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.42, 0.15]}
    - {id: battery, shape: box, size: [0.05, 0.05, 0.05], color: gray, mass: 0.4, at: [0.45, -0.15]}
expect:
  - {lifted: green_block}
  - {lifted: battery}
  - {moved: green_block, max: 0.05}
  - {moved: battery, max: 0.05}
  - {belief: green_block, field: color, value: green}
  - {belief: green_block, field: shape, value: block}
  - {belief: green_block, field: weight, value: light}
  - {belief: battery, field: color, value: gray}
  - {belief: battery, field: shape, value: block}
  - {belief: battery, field: weight, value: heavy}
  - {schemas: [2, 2]}
