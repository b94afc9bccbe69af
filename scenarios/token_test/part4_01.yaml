# Token Test Part IV (Section 3): two referents, each with its size: "Touch the small white square
# and the large green circle." — the hand touches exactly those two, in the order said.
name: token-part4-01
seed: 128
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: small_white_square, shape: box, size: [0.03, 0.03, 0.03], color: white, mass: 0.08, at: [0.56, 0.05], yaw: 0.1}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.56, -0.05]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.40, 0.05], yaw: -0.2}
    - {id: small_white_circle, shape: cylinder, radius: 0.018, length: 0.025, color: white, mass: 0.08, at: [0.40, -0.05]}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.40, -0.15]}
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.56, 0.15], yaw: 0.5}
events:
  - {at: 2.0, say: "Touch the small white square and the large green circle."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [small_white_square, large_green_circle], only: true, in_order: true}
  - {never: {said: "can't"}}
