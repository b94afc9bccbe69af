# Vision (thesis §4.5.2, §4.7.2): ten objects of mixed colours and shapes. Two arrive during the
# run and two are taken away; every object on the table at the end has an object schema made
# from pixels, with its colour and shape, and the removed ones are forgotten. (The cans stand
# taller than they are wide: a squat cylinder seen from above is a disc, and is taken for one.)
name: ten-objects
seed: 1
motivations: [collision, social]
duration: 16
scene:
  objects:
    - {id: red_block, shape: box, size: [0.05, 0.05, 0.05], color: red, at: [0.35, -0.25], yaw: 0.3}
    - {id: green_ball, shape: sphere, radius: 0.03, color: green, at: [0.35, 0.0]}
    - {id: blue_can, shape: cylinder, radius: 0.025, length: 0.09, color: blue, at: [0.35, 0.25]}
    - {id: yellow_block, shape: box, size: [0.04, 0.04, 0.04], color: yellow, at: [0.50, -0.30], yaw: 0.7}
    - {id: white_ball, shape: sphere, radius: 0.035, color: white, at: [0.50, -0.10]}
    - {id: black_block, shape: box, size: [0.05, 0.05, 0.05], color: black, at: [0.50, 0.10]}
    - {id: gray_can, shape: cylinder, radius: 0.03, length: 0.06, color: gray, at: [0.50, 0.30]}
    - {id: red_apple, shape: apple, radius: 0.035, color: red, at: [0.65, -0.20]}
events:
  - {at: 4, add_object: {id: green_block, shape: box, size: [0.05, 0.05, 0.05], color: green, at: [0.65, 0.05]}}
  - {at: 5, add_object: {id: blue_ball, shape: sphere, radius: 0.03, color: blue, at: [0.65, 0.28]}}
  - {at: 8, remove_object: white_ball}
  - {at: 9, remove_object: gray_can}
expect:
  - {within: 3, schemas: [8, 8]}
  - {within: 7, schemas: [10, 10]}
  - {schemas: [8, 8]}
  - {belief: red_block, field: color, value: red}
  - {belief: green_ball, field: color, value: green}
  - {belief: blue_can, field: color, value: blue}
  - {belief: yellow_block, field: color, value: yellow}
  - {belief: black_block, field: color, value: black}
  - {belief: red_apple, field: color, value: red}
  - {belief: green_block, field: color, value: green}
  - {belief: blue_ball, field: color, value: blue}
  - {belief: red_block, field: shape, value: block}
  - {belief: green_ball, field: shape, value: ball}
  - {belief: blue_can, field: shape, value: cylinder}
  - {belief: yellow_block, field: shape, value: block}
  - {belief: black_block, field: shape, value: block}
  - {belief: red_apple, field: shape, value: apple}
  - {belief: green_block, field: shape, value: block}
  - {belief: blue_ball, field: shape, value: ball}
