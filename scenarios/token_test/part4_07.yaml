# Token Test Part IV (Section 3): two referents, each with its size: "Touch the large blue circle
# and the large red circle." — the hand touches exactly those two, in the order said.
name: token-part4-07
seed: 134
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, -0.05]}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.48, 0.15]}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, -0.15]}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.48, 0.05], yaw: 0.3}
    - {id: small_red_circle, shape: cylinder, radius: 0.018, length: 0.025, color: red, mass: 0.08, at: [0.40, -0.15]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, 0.05], yaw: -0.5}
events:
  - {at: 2.0, say: "Touch the large blue circle and the large red circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_blue_circle, large_red_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
