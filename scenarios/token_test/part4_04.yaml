# Token Test Part IV (Section 3): two referents, each with its size: "Touch the large white circle
# and the large yellow square." — the hand touches exactly those two, in the order said.
name: token-part4-04
seed: 161
duration: 36
motivations: [collision, social]
scene:
  objects:
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.48, -0.05]}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, 0.15], yaw: 0.4}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.56, -0.05]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.56, 0.15], yaw: -0.2}
    - {id: small_white_circle, shape: cylinder, radius: 0.018, length: 0.025, color: white, mass: 0.08, at: [0.56, -0.15]}
events:
  - {at: 2.0, say: "Touch the large white circle and the large yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 34, touched: [large_white_circle, large_yellow_square], only: true, in_order: true}
  - {never: {said: "can't"}}
