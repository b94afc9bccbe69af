# Token Test Part IV (Section 3): two referents, each with its size: "Touch the small blue circle
# and the small yellow square." — the hand touches exactly those two, in the order said.
name: token-part4-04
seed: 131
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: small_blue_circle, shape: cylinder, radius: 0.018, length: 0.025, color: blue, mass: 0.08, at: [0.48, 0.05]}
    - {id: small_yellow_square, shape: box, size: [0.03, 0.03, 0.03], color: yellow, mass: 0.08, at: [0.40, 0.15], yaw: 0.1}
    - {id: small_yellow_circle, shape: cylinder, radius: 0.018, length: 0.025, color: yellow, mass: 0.08, at: [0.40, -0.05]}
    - {id: small_green_square, shape: box, size: [0.03, 0.03, 0.03], color: green, mass: 0.08, at: [0.48, -0.15], yaw: 0.5}
    - {id: small_red_circle, shape: cylinder, radius: 0.018, length: 0.025, color: red, mass: 0.08, at: [0.56, 0.05]}
    - {id: small_blue_square, shape: box, size: [0.03, 0.03, 0.03], color: blue, mass: 0.08, at: [0.56, 0.15], yaw: -0.2}
events:
  - {at: 2.0, say: "Touch the small blue circle and the small yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [small_blue_circle, small_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
