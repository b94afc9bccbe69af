# Token Test Part V (thesis §5.2.1, sequencing): "Touch the blue square after touching the red
# square." — the red square first, then the blue square, nothing else.
name: token-part5-after
seed: 137
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.48, -0.05], yaw: 0.0}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.40, 0.15], yaw: -0.7}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.40, 0.05]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.40, -0.05], yaw: 0.0}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, 0.15]}
events:
  - {at: 2.0, say: "Touch the blue square after touching the red square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_square, large_blue_square], only: true, in_order: true}
  - {never: {said: "can't"}}
