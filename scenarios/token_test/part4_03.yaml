# Token Test Part IV (Section 3): two referents, each with its size: "Touch the small green square
# and the large white circle." — the hand touches exactly those two, in the order said.
name: token-part4-03
seed: 130
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: small_green_square, shape: box, size: [0.03, 0.03, 0.03], color: green, mass: 0.08, at: [0.56, 0.05], yaw: 0.3}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, -0.05]}
    - {id: small_green_circle, shape: cylinder, radius: 0.018, length: 0.025, color: green, mass: 0.08, at: [0.40, -0.05]}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.56, -0.15]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.40, -0.15], yaw: 0.5}
    - {id: small_white_square, shape: box, size: [0.03, 0.03, 0.03], color: white, mass: 0.08, at: [0.40, 0.05], yaw: -0.3}
events:
  - {at: 2.0, say: "Touch the small green square and the large white circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [small_green_square, large_white_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
