# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# blue square and the green square." — the hand touches exactly those two, in the order said.
name: token-part3-04
seed: 123
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.48, -0.05], yaw: 0.3}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.56, -0.05], yaw: -0.5}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, 0.15]}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.40, 0.15]}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.48, -0.15], yaw: -0.5}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, 0.05]}
events:
  - {at: 2.0, say: "Touch the blue square and the green square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_blue_square, large_green_square], only: true, in_order: true}
  - {never: {said: "can't"}}
