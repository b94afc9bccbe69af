# Token Test Part IV (Section 3): two referents, each with its size: "Touch the large red circle
# and the small yellow square." — the hand touches exactly those two, in the order said.
name: token-part4-06
seed: 133
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.48, -0.05]}
    - {id: small_yellow_square, shape: box, size: [0.03, 0.03, 0.03], color: yellow, mass: 0.08, at: [0.48, -0.15], yaw: -0.0}
    - {id: small_green_square, shape: box, size: [0.03, 0.03, 0.03], color: green, mass: 0.08, at: [0.56, -0.15], yaw: -0.3}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, 0.15], yaw: -0.2}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.56, 0.05], yaw: 0.1}
    - {id: small_red_circle, shape: cylinder, radius: 0.018, length: 0.025, color: red, mass: 0.08, at: [0.40, 0.05]}
events:
  - {at: 2.0, say: "Touch the large red circle and the small yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_red_circle, small_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
