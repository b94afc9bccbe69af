# Token Test Part II (Section 1): touch the <size> <colour> <shape>: "Touch the large red circle."
# — the hand touches exactly that token; others differ from it in one attribute only.
name: token-part2-02
seed: 111
duration: 22
motivations: [collision, social]
scene:
  objects:
    - {id: large_red_circle, shape: cylinder, radius: 0.03, length: 0.03, color: red, mass: 0.08, at: [0.40, 0.05]}
    - {id: large_white_circle, shape: cylinder, radius: 0.03, length: 0.03, color: white, mass: 0.08, at: [0.56, -0.15]}
    - {id: small_red_circle, shape: cylinder, radius: 0.018, length: 0.025, color: red, mass: 0.08, at: [0.48, -0.05]}
    - {id: large_red_square, shape: box, size: [0.05, 0.05, 0.05], color: red, mass: 0.08, at: [0.56, -0.05], yaw: 0.2}
    - {id: small_white_circle, shape: cylinder, radius: 0.018, length: 0.025, color: white, mass: 0.08, at: [0.48, 0.05]}
    - {id: large_green_square, shape: box, size: [0.05, 0.05, 0.05], color: green, mass: 0.08, at: [0.48, -0.15], yaw: 0.1}
events:
  - {at: 2.0, say: "Touch the large red circle."}
expect:
  - {said: "^okay$"}
  - {within: 20, touched: [large_red_circle], only: true}
  - {never: {said: "can't"}}
