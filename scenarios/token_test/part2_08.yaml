# Token Test Part II (Section 1): touch the <size> <colour> <shape>: "Touch the small blue
# square." — the hand touches exactly that token; others differ from it in one attribute only.
name: token-part2-08
seed: 117
duration: 22
motivations: [collision, social]
scene:
  objects:
    - {id: small_blue_square, shape: box, size: [0.03, 0.03, 0.03], color: blue, mass: 0.08, at: [0.48, 0.15], yaw: -0.7}
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.40, -0.05], yaw: -0.1}
    - {id: small_blue_circle, shape: cylinder, radius: 0.018, length: 0.025, color: blue, mass: 0.08, at: [0.56, -0.15]}
    - {id: small_white_square, shape: box, size: [0.03, 0.03, 0.03], color: white, mass: 0.08, at: [0.48, 0.05], yaw: 0.5}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.40, 0.05], yaw: -0.6}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, -0.15], yaw: -0.0}
events:
  - {at: 2.0, say: "Touch the small blue square."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [small_blue_square], only: true}
  - {never: {said: "can't"}}
