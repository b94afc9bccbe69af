# A regression of the body, the runner and vision: a block pushed across the table ends up near
# the other one, the robot's hand touches nothing, nothing is lifted, and the robot sees both.
name: push-block
seed: 3
motivations: [collision, social]
duration: 3
scene:
  objects:
    - {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.1, at: [0.45, -0.20]}
    - {id: red_ball, shape: sphere, radius: 0.03, color: red, mass: 0.05, at: [0.45, 0.10]}
events:
  - {at: 0.5, push: {id: green_block, velocity: [0, 1.2, 0]}}
  - {when: {lifted: red_ball}, say: "that should not happen"}
expect:
  - {moved: green_block, min: 0.10}
  - {within: 2.5, moved: green_block, min: 0.05}
  - {moved: red_ball, max: 0.01}
  - {never: {lifted: green_block}}
  - {never: {touched: [green_block]}}
  - {relation: [red_ball, left_of, green_block]}
  - {schemas: [2, 2]}
  - {belief: green_block, field: color, value: green}
  - {belief: red_ball, field: color, value: red}
