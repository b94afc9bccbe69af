# Thesis Interaction 2 (§1.1): "Group the green block and the gray block." The robot reaches for
# the battery (the gray block) to move it to the green block; the heavy battery slips out of the
# hand as it is lifted, so MoveObjectTo fails against weight: heavy, and the robot lifts the green
# block and puts it next to the battery instead.
name: interaction2-group-slip
seed: 2
duration: 35
motivations: [collision, social]
scene:
  objects:
    - {id: battery, shape: box, size: [0.05, 0.05, 0.05], color: gray, mass: 2.5, at: [0.50, -0.12]}
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.40, 0.18]}
events:
  - {at: 2.0, say: "Group the green block and the gray block."}
expect:
  - {within: 30, lifted: green_block}
  - {distance: [green_block, battery], max: 0.12}
  - {never: {lifted: battery}}
  - {belief: battery, field: weight, value: heavy}
  - {belief: green_block, field: weight, value: light}
  - {said: "(?i)okay"}
  - {schemas: [2, 2]}
