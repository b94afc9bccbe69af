# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# white circle and the red circle." — the hand touches exactly those two, in the order said.
name: token-part3-01
seed: 120
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.40, 0.15]}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.56, 0.15]}
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.40, -0.15], yaw: -0.6}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, -0.05], yaw: -0.2}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.56, 0.05]}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.56, -0.15]}
events:
  - {at: 2.0, say: "Touch the white circle and the red circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_circle, large_red_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
