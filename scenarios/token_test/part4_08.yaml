# Token Test Part IV (Section 3): two referents, each with its size: "Touch the large blue square
# and the small yellow square." — the hand touches exactly those two, in the order said.
name: token-part4-08
seed: 135
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.48, 0.15], yaw: 0.3}
    - {id: small_yellow_square, shape: box, size: [0.03, 0.03, 0.03], color: yellow, mass: 0.08, at: [0.40, 0.05], yaw: -0.5}
    - {id: small_blue_square, shape: box, size: [0.03, 0.03, 0.03], color: blue, mass: 0.08, at: [0.48, 0.05], yaw: 0.6}
    - {id: small_yellow_circle, shape: cylinder, radius: 0.018, length: 0.025, color: yellow, mass: 0.08, at: [0.40, -0.05]}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.48, -0.15], yaw: -0.6}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, -0.05]}
events:
  - {at: 2.0, say: "Touch the large blue square and the small yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_blue_square, small_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
