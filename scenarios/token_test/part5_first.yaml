# Token Test Part V (thesis §5.2.1, sequencing): "First touch the yellow circle, then touch the
# blue square." — the yellow circle first, then the blue square, nothing else.
name: token-part5-first
seed: 162
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.40, 0.15]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.40, -0.05], yaw: -0.0}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.56, 0.15], yaw: 0.6}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, 0.05], yaw: -0.5}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.56, 0.05]}
events:
  - {at: 2.0, say: "First touch the yellow circle, then touch the blue square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_yellow_circle, large_blue_square], only: true, in_order: true}
  - {never: {said: "can't"}}
