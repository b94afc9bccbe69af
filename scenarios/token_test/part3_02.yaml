# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# white square and the green square." — the hand touches exactly those two, in the order said.
name: token-part3-02
seed: 121
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.40, 0.05], yaw: 0.7}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.56, -0.05], yaw: 0.4}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.48, -0.15], yaw: 0.7}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.48, 0.15], yaw: -0.6}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, 0.05]}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.40, 0.15]}
events:
  - {at: 2.0, say: "Touch the white square and the green square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_square, large_green_square], only: true, in_order: true}
  - {never: {said: "can't"}}
