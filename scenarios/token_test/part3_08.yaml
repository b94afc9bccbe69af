# Token Test Part III (Section 2): touch the <colour> <shape> and the <colour> <shape>: "Touch the
# green circle and the blue circle." — the hand touches exactly those two, in the order said.
name: token-part3-08
seed: 127
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.48, -0.15]}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, 0.15]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.56, -0.05], yaw: 0.2}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.48, 0.05], yaw: 0.5}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, 0.05]}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, -0.05], yaw: -0.6}
events:
  - {at: 2.0, say: "Touch the green circle and the blue circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_green_circle, large_blue_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
