# Token Test Part II (Section 1): touch the <size> <colour> <shape>: "Touch the large yellow
# square." — the hand touches exactly that token; others differ from it in one attribute only.
name: token-part2-06
seed: 115
duration: 22
motivations: [collision, social]
scene:
  objects:
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.56, 0.15], yaw: 0.2}
    - {id: small_yellow_square, shape: box, size: [0.03, 0.03, 0.03], color: yellow, mass: 0.08, at: [0.56, 0.05], yaw: -0.2}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.56, -0.15]}
    - {id: large_white_square, shape: box, size: [0.05, 0.05, 0.05], color: white, mass: 0.08, at: [0.40, -0.05], yaw: 0.5}
    - {id: small_red_square, shape: box, size: [0.03, 0.03, 0.03], color: red, mass: 0.08, at: [0.48, 0.15], yaw: 0.6}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.48, -0.15]}
events:
  - {at: 2.0, say: "Touch the large yellow square."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [large_yellow_square], only: true}
  - {never: {said: "can't"}}
