# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# red circle and the yellow square." — the hand touches exactly those two, in the order said.
name: token-part3-07
seed: 126
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.56, -0.15]}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, 0.15], yaw: 0.6}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.40, 0.05], yaw: -0.0}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, 0.15]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.48, -0.05], yaw: -0.2}
events:
  - {at: 2.0, say: "Touch the red circle and the yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_circle, large_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
