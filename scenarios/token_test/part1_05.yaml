# Token Test Part I (thesis §5.2, Section 1 without sizes): touch the <colour> <shape>: "Touch the
# blue square." — the hand touches exactly that token; others differ from it in one attribute
# only.
name: token-part1-05
seed: 160
duration: 22
motivations: [collision, social]
scene:
  objects:
    - {id: large_blue_square, shape: box, size: [0.05, 0.05, 0.05], color: blue, mass: 0.08, at: [0.56, 0.05], yaw: 0.4}
    - {id: large_yellow_square, shape: box, size: [0.05, 0.05, 0.05], color: yellow, mass: 0.08, at: [0.40, 0.15], yaw: -0.2}
    - {id: large_blue_circle, shape: cylinder, radius: 0.03, length: 0.03, color: blue, mass: 0.08, at: [0.48, 0.15]}
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.48, -0.15]}
    - {id: large_green_circle, shape: cylinder, radius: 0.03, length: 0.03, color: green, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_yellow_circle, shape: cylinder, radius: 0.03, length: 0.03, color: yellow, mass: 0.08, at: [0.56, -0.05]}
events:
  - {at: 2.0, say: "Touch the blue square."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [large_blue_square], only: true}
  - {never: {said: "can't"}}
