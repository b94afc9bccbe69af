# Thesis Interaction 3 (§1.1.4, narrated in §4.10): "Group the green block and the red apple."
# The robot starts from what it learned in Interaction 2 (the outcome database that scenario
# writes: MoveObjectTo failed on the heavy battery). It reaches for the red apple, but before it
# grasps it the person says "The red apple is heavy."; the told weight lowers the predicted
# success of moving the apple, the planner switches to moving the green block, and the robot
# puts the green block next to the apple.
name: interaction3-heavy-apple
after: interaction2_group_slip.yaml
seed: 3
duration: 35
motivations: [collision, social]
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.40, 0.18]}
    - {id: red_apple, shape: apple, radius: 0.03, color: red, mass: 0.2, at: [0.50, -0.12]}
events:
  - {at: 2.0, say: "Group the green block and the red apple."}
  - {when: {hand_near: red_apple, within: 0.20}, say: "The red apple is heavy."}
expect:
  - {never: {lifted: red_apple}}
  - {within: 30, lifted: green_block}
  - {distance: [green_block, red_apple], max: 0.12}
  - {belief: red_apple, field: weight, value: heavy}
  - {belief: red_apple, field: shape, value: apple}
  - {said: "(?i)okay"}
  - {schemas: [2, 2]}
